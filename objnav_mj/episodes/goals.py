"""A scene's goals per category: the instances an agent can be sent to (those with at least one
view point), with their view points on their storey. Every sampler version starts from these."""

from __future__ import annotations

from objnav_mj.episodes.schema import Goal
from objnav_mj.sim.world import World


def scene_goals(world: World, categories: list[str]) -> dict[str, list[Goal]]:
    """Category -> goals (instances with at least one view point), for categories present."""
    meta = world.scene.metadata.object_by_id()
    out: dict[str, list[Goal]] = {}
    for cat in categories:
        ids = world.instances_of(cat)
        if not ids:
            continue
        goals = []
        for iid, vps in world.view_points(ids).items():
            if len(vps) == 0:
                continue
            z = world.storey_z(world.instance_storey(iid))
            if iid in meta:
                pos = tuple(float(v) for v in meta[iid].position)
            else:
                c = world.instance_shapes[iid].centroid
                pos = (float(c.x), float(c.y), z)
            goals.append(
                Goal(
                    instance_id=iid,
                    object_category=cat,
                    position=pos,
                    view_points=[(float(x), float(y), z) for x, y in vps],
                )
            )
        if goals:
            out[cat] = goals
    return out
