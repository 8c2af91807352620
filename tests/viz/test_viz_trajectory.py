"""The episode picture shows things where the records say they are.

Pixel checks: draw a real episode, save the PNG, project recorded world coordinates through the
axes' own data -> pixel transform and read the PNG's colours there.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from objnav_mj.bench.viz.loading import agent_to_world, load_episode_view
from objnav_mj.bench.viz.trajectory import (
    TIME_CMAP,
    Layers,
    plot_episode,
    title_lines,
    world_of_gps,
)

DPI = 80


def render(view, layers: Layers, path: Path):
    """Save the picture and return (pixels HxWx3 int, world (N,2) -> (row, col) function)."""
    import matplotlib.pyplot as plt

    fig, ax = plot_episode(view, layers, dpi=DPI)
    fig.savefig(path, dpi=DPI)  # savefig draws: the transform below is the final layout's
    height = float(fig.bbox.height)  # display units are canvas pixels, y up
    trans = ax.transData

    def to_px(xy: np.ndarray) -> np.ndarray:
        disp = trans.transform(np.asarray(xy, float).reshape(-1, 2))
        return np.stack([height - disp[:, 1], disp[:, 0]], axis=1)  # row from the top, col

    plt.close(fig)
    pixels = np.asarray(Image.open(path).convert("RGB")).astype(int)
    assert abs(pixels.shape[0] - height) < 1.0
    return pixels, to_px


def test_agent_to_world_inverts_the_simulator_gps():
    # start at (2, 3) facing +y: the agent's "forward" (x) is world +y, its "left" (y) world -x
    out = agent_to_world(np.array([[1.0, 0.0], [0.0, 1.0]]), (2.0, 3.0), math.pi / 2)
    np.testing.assert_allclose(out, [[2.0, 4.0], [1.0, 3.0]], atol=1e-12)


def test_recorded_gps_placed_in_world_equals_recorded_positions(run_dir, episode_ids):
    for eid in episode_ids:
        view = load_episode_view(run_dir, eid)
        n = len(view.agent_steps)
        assert n > 0
        err = np.abs(world_of_gps(view) - view.positions[:n]).max()
        assert err < 2e-3, f"{eid}: gps -> world differs from the pose by {err:.4f} m"


def _colour_hits(pixels, rows_cols, candidates):
    """Per point: min RGB distance between a pixel near it and any of its candidate colours."""
    out = []
    h, w = pixels.shape[:2]
    for (r, c), cands in zip(rows_cols, candidates, strict=True):
        r, c = int(round(r)), int(round(c))
        if not (0 <= r < h and 0 <= c < w):
            out.append(np.inf)
            continue
        # the line is ~3 px wide: look at the 3x3 block around the projected point
        block = pixels[max(r - 1, 0) : r + 2, max(c - 1, 0) : c + 2].reshape(-1, 1, 3)
        out.append(float(np.min(np.linalg.norm(block - cands[None], axis=2))))
    return np.array(out)


def test_trajectory_pixels_are_where_the_poses_say(run_dir, episode_ids, tmp_path):
    import matplotlib as mpl

    view = load_episode_view(run_dir, episode_ids[0])
    pos = view.positions
    n = len(pos)
    layers = Layers(value=False, view_points=False, waypoints=False)
    pixels, to_px = render(view, layers, tmp_path / "traj.png")
    px = to_px(pos)
    # points clear of the start / stop markers (drawn over the line)
    far = np.hypot(*(px - px[0]).T) > 14
    far &= np.hypot(*(px - px[-1]).T) > 14
    hit = np.array([bool(i.get("collided")) for i in view.infos])
    keep = np.nonzero(far & ~hit)[0]
    assert len(keep) >= 3, "episode too short to check"
    cmap = mpl.colormaps[TIME_CMAP]
    norm = mpl.colors.Normalize(0, n - 1)
    seg_colour = (np.array([cmap(norm(k + 0.5))[:3] for k in range(n - 1)]) * 255).astype(int)
    # candidate colours at a pose: the segments that start or end within 3 px of it
    cands = []
    for t in keep:
        near = np.nonzero(np.hypot(*(px - px[t]).T) < 3)[0]
        segs = sorted({k for j in near for k in (j - 1, j) if 0 <= k < n - 1})
        cands.append(seg_colour[segs])
    dist = _colour_hits(pixels, px[keep], cands)
    assert np.mean(dist < 40) > 0.9, f"trajectory colour missing at poses: {dist}"
    # control: the same test on the picture without the trajectory must fail
    bare, to_px_bare = render(view, Layers(value=False, view_points=False, waypoints=False,
                                           trajectory=False), tmp_path / "bare.png")  # fmt: skip
    dist_bare = _colour_hits(bare, to_px_bare(pos)[keep], cands)
    assert np.mean(dist_bare < 40) < 0.2
    # the colour runs in time: early poses cyan-ish, late ones magenta-ish ('cool' colormap)
    first, last = seg_colour[0], seg_colour[-1]
    assert first[1] > last[1] and last[0] > first[0]


def test_value_overlay_is_in_the_world_frame(run_dir, episode_ids, tmp_path):
    view = load_episode_view(run_dir, episode_ids[0])
    snap = view.snapshot
    assert snap is not None and snap["explored"].any()
    only_house = Layers(value=False, view_points=False, waypoints=False, trajectory=False)
    with_value = Layers(value=True, view_points=False, waypoints=False, trajectory=False)
    a, to_a = render(view, with_value, tmp_path / "value.png")
    b, to_b = render(view, only_house, tmp_path / "house.png")
    explored = snap["explored"].astype(bool)
    cpm = float(snap["cells_per_metre"])
    ox, oy = np.asarray(snap["origin_xy"], float)
    # interior cells (3x3 neighbourhood of the same kind), away from the snapshot's edge
    from scipy.ndimage import binary_erosion

    inner_explored = binary_erosion(explored, iterations=2)
    inner_unknown = binary_erosion(~explored, iterations=3, border_value=0)
    rng = np.random.default_rng(0)

    def changed(mask: np.ndarray) -> float:
        rows, cols = np.nonzero(mask)
        pick = rng.choice(len(rows), size=min(150, len(rows)), replace=False)
        xy_agent = np.stack([ox + (cols[pick] + 0.5) / cpm, oy + (rows[pick] + 0.5) / cpm], 1)
        world = agent_to_world(xy_agent, view.start_xy, view.start_heading)
        lo, hi = np.asarray(view.metadata.bounds_min), np.asarray(view.metadata.bounds_max)
        world = world[np.all((world > lo) & (world < hi), axis=1)]  # inside the drawn house
        assert len(world) > 10
        pa, pb = to_a(world).round().astype(int), to_b(world).round().astype(int)
        diff = np.abs(a[pa[:, 0], pa[:, 1]] - b[pb[:, 0], pb[:, 1]]).sum(axis=1)
        return float(np.mean(diff > 12))

    assert changed(inner_explored) > 0.9
    if inner_unknown.any():
        assert changed(inner_unknown) < 0.1


def test_waypoints_and_goals_are_drawn(run_dir, episode_ids, tmp_path):
    view = load_episode_view(run_dir, episode_ids[0])
    wps = view.waypoints_world()
    layers_on = Layers(value=False, trajectory=False, view_points=True, waypoints=True)
    layers_off = Layers(value=False, trajectory=False, view_points=False, waypoints=False)
    a, to_a = render(view, layers_on, tmp_path / "on.png")
    b, to_b = render(view, layers_off, tmp_path / "off.png")
    vps = np.concatenate([np.asarray(g.view_points, float)[:, :2] for g in view.episode.goals])
    pa, pb = to_a(vps).round().astype(int), to_b(vps).round().astype(int)
    diff = np.abs(a[pa[:, 0], pa[:, 1]] - b[pb[:, 0], pb[:, 1]]).sum(axis=1)
    assert np.mean(diff > 30) > 0.5, "view points not visible where the episode puts them"
    if wps:
        pts = np.array([p for _, p in wps])
        # the diamond outline passes ~3 px from its centre: look in a 7x7 box
        pa = to_a(pts).round().astype(int)
        pb = to_b(pts).round().astype(int)
        found = [
            np.abs(a[r - 3 : r + 4, c - 3 : c + 4] - b[q - 3 : q + 4, d - 3 : d + 4]).sum(-1).max()
            > 60
            for (r, c), (q, d) in zip(pa, pb, strict=True)
        ]
        assert np.mean(found) > 0.8


def test_title_gives_outcome_and_failure_tag(run_dir, episode_ids):
    for eid in episode_ids:
        view = load_episode_view(run_dir, eid)
        title = title_lines(view)
        assert eid in title and view.record["object_category"] in title
        if view.record["success"]:
            assert "SUCCESS" in title
        else:
            assert f"FAILURE: {view.record['failure_mode']}" in title


@pytest.mark.parametrize("episode", ["no_such_episode"])
def test_unknown_episode_is_a_clear_error(run_dir, episode):
    from objnav_mj.bench.viz.loading import VizError

    with pytest.raises(VizError, match="no finished episode 'no_such_episode'"):
        load_episode_view(run_dir, episode)
