"""Rebuild an exported detector's ONNX graph with the current `DeployedNet`, same weights.

    python scripts/reexport_detector.py objnav_mj/agent/data/detector.onnx OUT.onnx

The torch checkpoint of the committed detector lived on the machine that trained it; its
weights are recovered from the ONNX file (`load_onnx_weights`: batch norms are folded into the
convolutions) and written again through `export.write_graph`, so a change to what the graph
computes around the net (normalisation, the best class and its probability) reaches the
committed model without retraining. The model card is copied beside OUT unchanged. Prints
how far the two graphs' outputs are apart on the mini split's frames: the labels must agree
on every pixel.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np


def main() -> None:
    """Re-export, then compare both graphs on rendered frames."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model", type=Path, help="exported detector (.onnx, card .json beside it)")
    ap.add_argument("out", type=Path, help="new .onnx (its card is copied beside it)")
    ap.add_argument("--frames", type=int, default=60, help="frames per mini house to compare")
    args = ap.parse_args()

    from objnav_mj.agent.learned_detector import LearnedDetector, card_path_for
    from objnav_mj.paths import scenes_dir
    from objnav_mj.perception.export import write_graph
    from objnav_mj.perception.frames import render_pose, sample_poses
    from objnav_mj.perception.model import make_model
    from objnav_mj.perception.onnx_weights import load_onnx_weights
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.renderer import EgoRenderer
    from objnav_mj.sim.world import World

    card = json.loads(card_path_for(args.model).read_text())
    cfg = card["train_config"]
    net = make_model(cfg["arch"], len(card["labels"]), int(cfg["width"]))
    load_onnx_weights(net, args.model)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_graph(net.eval(), int(card["input_width"]), int(card["input_height"]), args.out)
    shutil.copyfile(card_path_for(args.model), card_path_for(args.out))

    old, new = LearnedDetector(args.model), LearnedDetector(args.out)
    sim = SimConfig()
    frames = label_diff = flips = 0
    conf_diff = 0.0
    for house in sorted(scenes_dir("mini").glob("house_*.xml")):
        world = World(house, sim)
        renderer = EgoRenderer(sim.width, sim.height, sim.min_depth, sim.max_depth)
        renderer.set_scene(world.scene)
        for pose in sample_poses(world, np.random.default_rng(0), args.frames, sim):
            rgb, depth, _ = render_pose(world, renderer, pose)
            la, ca = old.network_outputs(rgb, depth)
            lb, cb = new.network_outputs(rgb, depth)
            frames += 1
            label_diff += int((la != lb).sum())
            conf_diff = max(conf_diff, float(np.abs(ca - cb).max()))
            flips += int(((ca < old.threshold) != (cb < new.threshold)).sum())
        renderer.close()
    print(f"wrote {args.out}: {frames} frames compared, {label_diff} label pixels differ, ")
    print(f"max |probability difference| {conf_diff:.2g}, {flips} pixels cross the threshold")
    if label_diff:
        raise SystemExit("the re-exported graph labels some pixels differently")


if __name__ == "__main__":
    main()
