"""The v2 sampler on the hand-written two-storey scene: every rule holds on what it samples."""

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.episodes.checks import goal_visible_from_start, start_room_has_goal
from objnav_mj.episodes.sampling_v2 import (
    SamplingConfigV2,
    SamplingConfigV3,
    sample_scene_episodes_v2,
)
from objnav_mj.episodes.schema import episodes_to_bytes
from objnav_mj.sim.collision import agent_collides

SCENE = Path(__file__).parents[1] / "sim" / "data" / "house_two_storey.xml"
SCENE_ID = "data/house_two_storey.xml"
# the planner check is the oracle's A* (slow across storeys); the oracle test covers it
FAST = SamplingConfigV2(check_plan=False)


@pytest.fixture(scope="module")
def episodes(two_storey_world):
    return sample_scene_episodes_v2(two_storey_world, SCENE_ID, 5, np.random.default_rng(3), FAST)


@pytest.mark.slow
def test_v2_rules_hold_on_every_episode(two_storey_world, episodes):
    assert len(episodes) == 5
    for ep in episodes:
        x, y, z = ep.start_position
        ids = [g.instance_id for g in ep.goals]
        assert ep.info["geodesic_distance"] >= 3.0
        assert z in (0.0, 3.0)  # on a storey's floor, not on the stairs
        assert not agent_collides(two_storey_world.scene, x, y, 0.0, z)
        assert not goal_visible_from_start(two_storey_world, (x, y, z), ids)
        assert not start_room_has_goal(two_storey_world, (x, y), two_storey_world.storey_of(z), ids)
        geo = two_storey_world.geodesic(
            two_storey_world.category_field(ep.object_category), np.array([x, y]), z
        )
        assert geo == pytest.approx(ep.info["geodesic_distance"], abs=0.06)
        goal_storeys = {two_storey_world.instance_storey(i) for i in ids}
        assert ep.info["cross_storey"] == float(two_storey_world.storey_of(z) not in goal_storeys)
    # two of five start on the storey without any goal instance (40%)
    assert sum(ep.info["cross_storey"] for ep in episodes) == 2
    # categories: the single-instance ones come first, no category twice in 5 episodes
    counts = Counter(ep.object_category for ep in episodes)
    assert max(counts.values()) == 1 and "chair" not in counts


@pytest.mark.slow
def test_v2_sampling_is_deterministic(two_storey_world, episodes):
    again = sample_scene_episodes_v2(two_storey_world, SCENE_ID, 5, np.random.default_rng(3), FAST)
    assert episodes_to_bytes(again) == episodes_to_bytes(episodes)


def test_visibility_check_sees_a_goal_in_plain_view(two_storey_world):
    """The check can fail: from the middle of the living room the sofa and tv are in view."""
    sofa = two_storey_world.instances_of("sofa")
    assert goal_visible_from_start(two_storey_world, (6.0, 3.5, 0.0), sofa)
    # the bed upstairs is not visible from the ground floor
    assert not goal_visible_from_start(
        two_storey_world, (6.0, 3.5, 0.0), two_storey_world.instances_of("bed")
    )


def test_visibility_check_reaches_past_the_depth_range_when_asked(two_storey_world):
    """From the house's far corner the tv is more than 5 m away: the v2 check (the depth range)
    misses it, sampler 3's (as far as the camera renders) sees it."""
    tv = two_storey_world.instances_of("tv_monitor")
    corner = (0.425, 1.325, 0.0)
    assert not goal_visible_from_start(two_storey_world, corner, tv)
    v3 = SamplingConfigV3()
    assert goal_visible_from_start(
        two_storey_world, corner, tv, v3.visibility_stride_px, v3.visibility_range_m
    )


@pytest.mark.slow
def test_v2_sampler_follows_the_category_plan(two_storey_world):
    """A house's planned categories are the ones its episodes get (repeats included), and the
    cross-storey episodes take the planned categories whose instances share one storey."""
    plan = ["sofa", "sofa", "bed", "tv_monitor", "plant"]
    episodes = sample_scene_episodes_v2(
        two_storey_world, SCENE_ID, 5, np.random.default_rng(5), FAST, planned=plan
    )
    assert sorted(e.object_category for e in episodes) == sorted(plan)
    assert sum(e.info["cross_storey"] for e in episodes) == 2
    assert [e.episode_id for e in episodes] == sorted(e.episode_id for e in episodes)


@pytest.mark.slow
def test_v2_sampler_falls_back_to_the_rarest_planned_category(two_storey_world):
    """A planned category without instances here is replaced by the split's rarest one."""
    plan = ["sofa", "bathtub", "bed", "tv_monitor", "plant"]
    rarest = ["toilet", "chair", "plant", "bed", "tv_monitor", "sofa"]
    episodes = sample_scene_episodes_v2(
        two_storey_world,
        SCENE_ID,
        5,
        np.random.default_rng(5),
        FAST,
        planned=plan,
        rarest_first=rarest,
    )
    got = Counter(e.object_category for e in episodes)
    assert got["toilet"] == 1 and got["sofa"] == 1 and got["bed"] == 1


def test_strata_quotas_give_the_split_its_d0_histogram_exactly():
    from objnav_mj.episodes.sampling_v2 import strata_quotas

    cfg = SamplingConfigV2(strata_weights=[1, 2, 2, 2, 1.5, 0])
    per_house = strata_quotas(cfg, houses=60, count=5, rng=np.random.default_rng(0))
    assert len(per_house) == 60 and all(len(h) == 5 for h in per_house)
    counts = Counter(i for house in per_house for i in house)
    # 300 episodes in shares 1 : 2 : 2 : 2 : 1.5 : 0 (largest remainder)
    assert [counts[i] for i in range(6)] == [35, 71, 71, 70, 53, 0]
    again = strata_quotas(cfg, houses=60, count=5, rng=np.random.default_rng(0))
    assert again == per_house
    # equal weights: one sixth each
    default = strata_quotas(
        SamplingConfigV2(strata_weights=[1] * 6), 60, 5, np.random.default_rng(1)
    )
    assert set(Counter(i for h in default for i in h).values()) == {50}


def test_default_strata_plan_nothing_under_six_metres():
    """Sampler 2.2.0: the 3-6 m stratum, where a random walk solves about half its episodes, gets
    no planned episode (only relaxed starts land there); the five others share equally. Custom
    strata without weights get equal shares, not the default's."""
    from objnav_mj.episodes.sampling_v2 import strata_quotas

    counts = Counter(
        i for h in strata_quotas(SamplingConfigV2(), 60, 5, np.random.default_rng(2)) for i in h
    )
    assert counts[0] == 0 and [counts[i] for i in range(1, 6)] == [60] * 5
    custom = SamplingConfigV2(strata=[(3.0, 5.0), (5.0, 7.0)])
    assert custom.strata_weights is None
    assert custom.stratum_shares().tolist() == [0.5, 0.5]


def test_strata_weights_must_match_the_strata():
    with pytest.raises(ValueError, match="one weight >= 0 per stratum"):
        SamplingConfigV2(strata_weights=[1.0, 2.0])
    with pytest.raises(ValueError, match="not all zero"):
        SamplingConfigV2(strata_weights=[0] * 6)


@pytest.mark.slow
def test_v2_sampler_takes_its_planned_strata(two_storey_world):
    """Given the split's strata for this house, episode j starts in stratum planned[j], or in a
    shorter one when its category has no valid start there (the relaxation order). Same-storey
    starts here lie 3-9 m from a goal (cross-storey ones further, so they are left out)."""
    cfg = SamplingConfigV2(
        check_plan=False, cross_storey_share=0.0, strata=[(3.0, 5.0), (5.0, 7.0), (7.0, 9.0)]
    )
    planned = [0, 0, 1, 1, 2]
    episodes = sample_scene_episodes_v2(
        two_storey_world, SCENE_ID, 5, np.random.default_rng(4), cfg, planned_strata=planned
    )
    assert [e.episode_id[-1] for e in episodes] == list("01234")
    exact = 0
    for e, k in zip(episodes, planned, strict=True):
        lo, hi = cfg.strata[k]
        assert 3.0 <= e.info["geodesic_distance"] < hi
        exact += e.info["geodesic_distance"] >= lo
    assert exact >= 4


@pytest.mark.slow
def test_off_plan_fallback_prefers_a_single_instance_category(two_storey_world):
    """When no planned category is left for a slot, a category the house holds once comes
    before a rarer one it holds twice (chair: two instances here), so the split keeps the
    single-instance share its plan made."""
    plan = ["sofa", "bathtub", "bed", "tv_monitor", "plant"]
    rarest = ["chair", "toilet", "plant", "bed", "tv_monitor", "sofa"]
    episodes = sample_scene_episodes_v2(
        two_storey_world,
        SCENE_ID,
        5,
        np.random.default_rng(5),
        FAST,
        planned=plan,
        rarest_first=rarest,
    )
    got = Counter(e.object_category for e in episodes)
    assert got["toilet"] == 1 and got["chair"] == 0


def test_each_sampler_plans_its_own_d0_strata(tmp_path, monkeypatch):
    """Sampler 3's split plan deals d0 strata from 12 m (half from 20 m) when no sampling
    config is given, sampler 2's from 6 m: each recipe's defaults reach its planner."""
    import shutil

    from objnav_mj.episodes import sampling

    for i in range(8):
        shutil.copy(SCENE, tmp_path / f"h{i}.xml")
        shutil.copy(SCENE.with_suffix(".json"), tmp_path / f"h{i}.json")
    planned = []
    monkeypatch.setattr(sampling, "_scene_episodes", lambda job: planned.append(job) or [])

    def dealt(number: int) -> Counter:
        planned.clear()
        sampling.generate_episodes_for_dir(tmp_path, 5, 0, sampler=number)
        return Counter(k for job in planned for k in job.plan.strata)

    v3, v2 = dealt(3), dealt(2)
    assert set(v3) == {3, 4, 5} and v3[5] == 20 and v3[3] == v3[4] == 10
    assert set(v2) == {1, 2, 3, 4, 5}
