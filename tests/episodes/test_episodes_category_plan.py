"""The split-wide category plan: shares, caps, single-instance preference, seeding, fallbacks."""

from collections import Counter

import numpy as np
import pytest

from objnav_mj.episodes.category_plan import CategoryPlanError, plan_categories

CATS = ["bed", "chair", "plant", "sofa", "toilet", "tv_monitor"]


def _houses(n: int, seed: int = 0) -> list[dict[str, int]]:
    """Houses like the v2 generator's: a sofa or two, many chairs and plants, some single TVs."""
    rng = np.random.default_rng(seed)
    return [
        {
            "bed": int(rng.integers(1, 5)),
            "chair": int(rng.integers(3, 10)),
            "plant": int(rng.integers(3, 12)),
            "sofa": int(rng.integers(1, 3)),
            "toilet": int(rng.integers(1, 3)),
            "tv_monitor": int(rng.integers(1, 4)),
        }
        for _ in range(n)
    ]


def _single_share(houses: list[dict[str, int]], plans: list[list[str]]) -> float:
    slots = [(h, c) for h, plan in zip(houses, plans, strict=True) for c in plan]
    return sum(h[c] == 1 for h, c in slots) / len(slots)


def test_plan_meets_shares_and_caps_and_prefers_single_instances():
    houses = _houses(60)
    plans = plan_categories(houses, CATS, 5, np.random.default_rng(1))
    assert all(len(p) == 5 for p in plans)
    shares = Counter(c for p in plans for c in p)
    for cat in CATS:
        assert 0.12 * 300 <= shares[cat] <= 0.22 * 300, (cat, shares)
    for house, plan in zip(houses, plans, strict=True):
        for cat, n in Counter(plan).items():
            assert house[cat] >= 1
            assert n <= (3 if house[cat] == 1 else 2)
    # a per-house plan (the old rule: least used first) gets far fewer single instances
    naive = [sorted(h, key=lambda c: (h[c] != 1, c))[:5] for h in houses]
    assert _single_share(houses, plans) > _single_share(houses, naive) + 0.05


def test_plan_is_seeded():
    houses = _houses(40)
    a = plan_categories(houses, CATS, 5, np.random.default_rng(7))
    b = plan_categories(houses, CATS, 5, np.random.default_rng(7))
    c = plan_categories(houses, CATS, 5, np.random.default_rng(8))
    assert a == b
    assert a != c


def test_infeasible_bounds_are_relaxed_and_empty_houses_get_nothing():
    # one house with two categories cannot give every category >= 12% nor 5 episodes under caps
    plans = plan_categories([{"sofa": 1, "bed": 3}, {}], CATS, 5, np.random.default_rng(0))
    assert len(plans[0]) == 5 and set(plans[0]) <= {"sofa", "bed"}
    assert plans[1] == []


def test_bad_counts_are_refused():
    with pytest.raises(CategoryPlanError, match="counts"):
        plan_categories([{"sofa": -1}], CATS, 5, np.random.default_rng(0))
    with pytest.raises(CategoryPlanError, match="share_bounds"):
        plan_categories([{"sofa": 1}], CATS, 5, np.random.default_rng(0), share_bounds=(0.3, 0.2))


def test_reserved_slots_come_from_the_reserved_categories():
    """A two-storey house's cross-storey episodes need categories on one storey: reserved."""
    houses = _houses(30, seed=3)
    reserved = [({"bed", "toilet"}, 2) if i % 2 else (set(), 0) for i in range(30)]
    plans = plan_categories(houses, CATS, 5, np.random.default_rng(2), reserved=reserved)
    for plan, (cats, n) in zip(plans, reserved, strict=True):
        assert sum(c in cats for c in plan) >= n
    free = plan_categories(houses, CATS, 5, np.random.default_rng(2))
    assert any(
        sum(c in cats for c in plan) < n for plan, (cats, n) in zip(free, reserved, strict=True)
    )
