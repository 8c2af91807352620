"""Split-wide goal-category plan of the v2 sampler: balanced categories, many single instances.

Sampling each house on its own cannot balance categories across a split (every house has a
sofa, few have a single plant) nor reach a share of single-instance episodes. So before the
houses are sampled, one small integer programme (scipy's HiGHS `milp`) decides how many
episodes of each category every house gets:

- each house gets exactly `per_house` episodes, from categories it holds;
- at most `max_single` episodes of a category the house holds once, `max_multi` of one it holds
  several times (episodes of a house are not all one category);
- every category's share of the split lies in `share_bounds`;
- a two-storey house's cross-storey episodes (`reserved`) get categories whose instances all
  stand on one storey (started on the other);
- subject to those, as many single-instance episodes as possible; a seeded random term, far
  smaller than one episode, breaks ties so the plan is one seed's choice, not the solver's.

Bounds that the houses cannot meet are dropped in that order (category shares, then the
per-house caps and reservations), with a log line; a house without any goal category gets no
slots.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np
from scipy.optimize import Bounds, LinearConstraint, milp

from objnav_mj.errors import ObjnavError

log = logging.getLogger(__name__)

TIE_BREAK_SCALE = 1e-3
"""Size of the seeded tie-break term; summed over a split it stays under one episode's worth."""


class CategoryPlanError(ObjnavError, ValueError):
    """The plan's inputs are inconsistent (e.g. a count that is negative)."""


def plan_categories(
    counts: Sequence[dict[str, int]],
    categories: Sequence[str],
    per_house: int,
    rng: np.random.Generator,
    share_bounds: tuple[float, float] = (0.12, 0.22),
    max_single: int = 3,
    max_multi: int = 2,
    reserved: Sequence[tuple[set[str], int]] | None = None,
) -> list[list[str]]:
    """Per house, the goal categories of its episodes (sorted, with repeats).

    `counts[h][c]` is how many instances of category `c` house `h` holds (categories not in
    `categories` are ignored). Houses holding none of them get an empty list. `reserved[h] =
    (cats, n)`: at least `n` of house `h`'s episodes come from `cats`.
    """
    cats = list(categories)
    if per_house < 1:
        raise CategoryPlanError(f"per_house must be >= 1, got {per_house}")
    lo_share, hi_share = share_bounds
    if not 0.0 <= lo_share <= hi_share <= 1.0:
        raise CategoryPlanError(f"share_bounds must satisfy 0 <= lo <= hi <= 1, got {share_bounds}")
    table = np.array([[int(c.get(k, 0)) for k in cats] for c in counts], dtype=np.int64)
    table = table.reshape(len(counts), len(cats))
    if (table < 0).any():
        raise CategoryPlanError("instance counts must be >= 0")
    plans: list[list[str]] = [[] for _ in counts]
    active = np.flatnonzero((table > 0).any(axis=1))
    if len(active) == 0 or not cats:
        return plans
    held = table[active]
    single = (held == 1).astype(np.float64)
    tie = rng.random(held.shape) * TIE_BREAK_SCALE / held.size
    capped = np.where(held == 0, 0, np.where(held == 1, max_single, max_multi))
    uncapped = np.where(held == 0, 0, per_house)
    # a house whose caps cannot fill its slots drops its own caps (not the whole split's)
    short = capped.sum(axis=1) < per_house
    capped[short] = uncapped[short]
    need = np.zeros(held.shape)
    need_n = np.zeros(len(active))
    for i, h in enumerate(active):
        if reserved is not None:
            cats_h, n_h = reserved[h]
            need[i] = [k in cats_h for k in cats]
            # at most what the house's reserved categories can hold under its caps
            need_n[i] = min(n_h, per_house, int((capped[i] * need[i]).sum()))
    attempts = [(capped, True, True), (capped, False, True), (uncapped, False, False)]
    x = None
    for level, (upper, balance, keep) in enumerate(attempts):
        x = _solve(
            single + tie,
            upper,
            per_house,
            (lo_share, hi_share) if balance else None,
            (need, need_n) if keep and need_n.any() else None,
        )
        if x is not None:
            if level:
                log.info("category plan: relaxed to rule set %d (%s)", level, _RELAXED[level])
            break
    if x is None:  # unreachable: uncapped without shares is feasible for every active house
        raise CategoryPlanError("no category plan satisfies one episode per slot")
    for row, h in zip(x, active, strict=True):
        plans[h] = [cat for cat, n in zip(cats, row, strict=True) for _ in range(int(n))]
    return plans


_RELAXED = {1: "category shares dropped", 2: "per-house caps and reservations dropped"}


def _solve(
    gain: np.ndarray,
    upper: np.ndarray,
    per_house: int,
    shares: tuple[float, float] | None,
    reserved: tuple[np.ndarray, np.ndarray] | None,
) -> np.ndarray | None:
    """Integer episode counts house x category maximising `gain`, or None if infeasible."""
    houses, cats = gain.shape
    n = houses * cats
    rows = np.repeat(np.arange(houses), cats)
    per_house_sum = np.zeros((houses, n))
    per_house_sum[rows, np.arange(n)] = 1.0
    constraints = [LinearConstraint(per_house_sum, per_house, per_house)]
    if shares is not None:
        total = per_house * houses
        per_cat_sum = np.zeros((cats, n))
        per_cat_sum[np.tile(np.arange(cats), houses), np.arange(n)] = 1.0
        lo, hi = np.floor(shares[0] * total), np.ceil(shares[1] * total)
        constraints.append(LinearConstraint(per_cat_sum, lo, hi))
    if reserved is not None:
        mask, need_n = reserved
        constraints.append(LinearConstraint(per_house_sum * mask.ravel(), need_n, np.inf))
    result = milp(
        -gain.ravel(),
        constraints=constraints,
        integrality=np.ones(n),
        bounds=Bounds(0, upper.ravel().astype(np.float64)),
    )
    if not result.success or result.x is None:
        return None
    return np.round(result.x).astype(np.int64).reshape(houses, cats)
