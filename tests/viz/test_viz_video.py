"""Replay and video: the frames show what the agent saw and the map the VLM was sent."""

from __future__ import annotations

import numpy as np
from click.testing import CliRunner
from PIL import Image

from objnav_mj.bench.viz.frames import PANEL_H, compose_frame, text_lines
from objnav_mj.bench.viz.loading import load_episode_view
from objnav_mj.bench.viz.replay import EpisodeReplay
from objnav_mj.bench.viz.video import write_video
from objnav_mj.cli import main


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    mse = float(np.mean((a.astype(float) - b.astype(float)) ** 2))
    return 99.0 if mse == 0 else 10 * np.log10(255.0**2 / mse)


def test_replay_reproduces_what_the_agent_and_vlm_saw(run_dir, episode_ids):
    """Re-rendered RGB and re-drawn map images hash equal to what each exchange recorded."""
    view = load_episode_view(run_dir, episode_ids[0])
    assert view.exchanges, "the full agent on the prior backend must record VLM exchanges"
    replay = EpisodeReplay(view)
    try:
        frames = list(replay.frames())
        final = replay.final_map()
    finally:
        replay.close()
    assert len(frames) == len(view.agent_steps)
    checked = [f for f in frames if f.exchange is not None]
    assert checked and all(f.rgb_matches for f in checked)
    assert all(f.map_matches for f in checked)
    # and the rebuilt map ends where the agent's own snapshot ended
    np.testing.assert_array_equal(final["obstacle"], view.snapshot["obstacle"])
    np.testing.assert_array_equal(final["explored"], view.snapshot["explored"])


def test_replay_detects_a_different_pose(run_dir, episode_ids):
    """Control: a pose moved by 10 cm no longer matches the recorded image hash."""
    view = load_episode_view(run_dir, episode_ids[0])
    first = view.infos[0]
    view.steps["infos"][0] = {**first, "position": [first["position"][0] + 0.1,
                                                    *first["position"][1:]]}  # fmt: skip
    replay = EpisodeReplay(view)
    try:
        frame = next(replay.frames())
    finally:
        replay.close()
    assert frame.exchange is not None and frame.rgb_matches is False


def test_video_frames_hold_rgb_map_and_answer(run_dir, episode_ids, tmp_path):
    import imageio.v2 as imageio

    view = load_episode_view(run_dir, episode_ids[0])
    summary = write_video(view, tmp_path / "ep.mp4", fps=4, hold_s=0.5, max_steps=5)
    assert summary.replay_checked > 0 and summary.replay_mismatches == 0
    reader = imageio.get_reader(str(summary.path))
    decoded = [np.asarray(f) for f in reader]
    reader.close()
    assert len(decoded) == summary.frames == 5 + 2
    replay = EpisodeReplay(view)
    try:
        frames = [f for _, f in zip(range(5), replay.frames(), strict=False)]
    finally:
        replay.close()
    composed = compose_frame(frames[2], len(view.agent_steps))
    assert decoded[2].shape == composed.shape and composed.shape[0] == PANEL_H
    assert psnr(decoded[2], composed) > 28  # H.264 at quality 7
    # the RGB panel (below its caption) is the re-rendered observation
    w = frames[2].rgb.shape[1]
    assert psnr(composed[30:, :w], frames[2].rgb[30:]) > 99 - 1e-9
    # the map panel is the VLM's map image, scaled with nearest neighbour
    big = np.asarray(Image.fromarray(frames[2].map_image).resize((PANEL_H, PANEL_H), 0))
    assert np.array_equal(composed[30:, w : w + PANEL_H], big[30:])
    # the text panel is not blank, and its lines carry this step's VLM answer
    text = composed[:, w + PANEL_H :]
    assert (text < 100).mean() > 0.01
    parsed = frames[2].exchange["parsed"]
    lines = " | ".join(t for t, _, _ in text_lines(frames[2], len(view.agent_steps)))
    assert f"room: {parsed['room_type']}" in lines
    assert f"action {frames[2].record['action']}" in lines and "found:" in lines


def test_cli_show_episode_and_video(run_dir, episode_ids, tmp_path):
    runner = CliRunner()
    png = tmp_path / "ep.png"
    res = runner.invoke(main, ["show", "episode", str(run_dir), episode_ids[1], "--out", str(png)])
    assert res.exit_code == 0, res.output
    with Image.open(png) as im:
        assert im.width > 400 and im.height > 400
    mp4 = tmp_path / "ep.mp4"
    res = runner.invoke(
        main, ["video", str(run_dir), episode_ids[1], "--out", str(mp4), "--max-steps", "3"]
    )
    assert res.exit_code == 0, res.output
    assert mp4.stat().st_size > 1000 and "frames" in res.output
    bad = runner.invoke(main, ["video", str(run_dir), "nope", "--out", str(tmp_path / "x.mp4")])
    assert bad.exit_code == 2 and "no finished episode 'nope'" in bad.output
    wrong = runner.invoke(main, ["video", str(run_dir), episode_ids[1], "--out", "x.gif"])
    assert wrong.exit_code == 2 and "*.mp4" in wrong.output


def test_actions_are_read_off_poses_for_agents_without_records(run_dir, episode_ids):
    """Without step records (the oracle keeps none) the replay infers each action from the
    pose change; on a real run that must agree with what the agent recorded."""
    view = load_episode_view(run_dir, episode_ids[0])
    recorded = [s["action"] for s in view.agent_steps]
    view.steps["agent_steps"] = []
    replay = EpisodeReplay(view)
    try:
        inferred = [r["action"] for r in replay.records()]
    finally:
        replay.close()
    assert inferred == recorded
    assert len(set(recorded)) > 1  # the episode exercises more than one kind of action
