"""View points are near the object, navigable, and really see it (checked by rendering)."""

import numpy as np
from scipy import ndimage

from objnav_mj.sim.viewpoints import instance_footprint_mask


def test_view_points_are_navigable_and_near(world, sim_config):
    grid = world.grid
    for iid, vps in world.view_points(sorted(world.scene.instance_geoms)).items():
        assert len(vps) > 0, iid
        assert grid.is_navigable(vps).all()
        fp = instance_footprint_mask(world.scene, grid, iid)
        dist = ndimage.distance_transform_edt(~fp) * grid.cell_size
        cells = grid.world_to_cell(vps)
        assert (dist[cells[:, 0], cells[:, 1]] <= sim_config.view_point_radius + 1e-9).all()


def test_occluded_side_has_no_view_points(world):
    # the toilet (x 7.4-7.95, y 3.3-3.7) is in room B: nothing in room A can see it
    vps = world.view_points([6])[6]
    assert (vps[:, 0] > 4.0).all()
    # and the plant in room A's corner is seen from room A only
    plant = world.view_points([3])[3]
    assert (plant[:, 0] < 4.0).all()


def test_object_visible_in_render_from_view_points(env, byo_episodes):
    """Standing on a view point and facing the object, the semantic image shows it."""
    ep = next(e for e in byo_episodes if e.object_category == "toilet")
    env.reset(options={"episode": ep})
    rng = np.random.default_rng(1)
    goal = ep.goals[0]
    vps = np.asarray(goal.view_points)
    hits = 0
    for vp in vps[rng.choice(len(vps), 10, replace=False)]:
        env.position = vp[:2].copy()
        env.heading = float(np.arctan2(goal.position[1] - vp[1], goal.position[0] - vp[0]))
        obs = env._observe()
        hits += int((obs["semantic"] == goal.instance_id).sum() > 0)
    assert hits == 10
