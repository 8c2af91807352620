"""A net recovered from its ONNX export computes what the export does, and trains on from it."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")
ort = pytest.importorskip("onnxruntime")

from objnav_mj.agent.learned_detector import network_input  # noqa: E402
from objnav_mj.perception.export import DeployedNet, write_graph  # noqa: E402
from objnav_mj.perception.model import make_model  # noqa: E402
from objnav_mj.perception.onnx_weights import (  # noqa: E402
    OnnxWeightsError,
    load_onnx_weights,
    onnx_training_facts,
)
from objnav_mj.perception.train import TrainConfig, TrainError, train  # noqa: E402

H, W, CLASSES = 24, 32, 5


def _randomised(arch: str, width: int, seed: int) -> torch.nn.Module:
    """A net whose batch norms have non-trivial statistics and affine parameters."""
    torch.manual_seed(seed)
    net = make_model(arch, CLASSES, width)
    with torch.no_grad():
        for m in net.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.running_mean.uniform_(-0.5, 0.5)
                m.running_var.uniform_(0.5, 2.0)
                m.weight.uniform_(0.5, 1.5)
                m.bias.uniform_(-0.3, 0.3)
    return net.eval()


def _export(net: torch.nn.Module, path) -> None:
    write_graph(net, W, H, path)


def _inputs(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    rgb = rng.integers(0, 255, (1, H, W, 3), dtype=np.uint8)
    return rgb, rng.uniform(0.0, 5.0, (1, H, W)).astype(np.float32)


@pytest.mark.parametrize("arch", ["unet", "fpn"])
def test_recovered_net_matches_the_onnx_graph(tmp_path, arch):
    path = tmp_path / "net.onnx"
    _export(_randomised(arch, 8, seed=1), path)
    fresh = make_model(arch, CLASSES, 8).eval()
    rgb, depth = _inputs(2)
    with torch.no_grad():
        before = DeployedNet(fresh)(torch.from_numpy(rgb), torch.from_numpy(depth))[1].numpy()
    load_onnx_weights(fresh, path)
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    label, conf = sess.run(None, {"rgb": rgb, "depth": depth})
    with torch.no_grad():
        got_label, got_conf = DeployedNet(fresh.eval())(
            torch.from_numpy(rgb), torch.from_numpy(depth)
        )
    assert np.abs(got_conf.numpy() - conf).max() < 1e-4
    assert (got_label.numpy() == label).mean() > 0.999
    assert np.abs(before - conf).max() > 1e-2  # the weights did change


def test_other_width_or_arch_is_refused_naming_the_file(tmp_path):
    path = tmp_path / "net.onnx"
    _export(_randomised("unet", 8, seed=1), path)
    with pytest.raises(OnnxWeightsError, match=r"net\.onnx.*shape"):
        load_onnx_weights(make_model("unet", CLASSES, 12), path)
    with pytest.raises(OnnxWeightsError, match=r"net\.onnx.*convolutions"):
        load_onnx_weights(make_model("fpn", CLASSES, 8), path)
    bad = tmp_path / "bad.onnx"
    bad.write_bytes(b"not a model")
    with pytest.raises(OnnxWeightsError, match="bad.onnx"):
        load_onnx_weights(make_model("unet", CLASSES, 8), bad)


def test_training_facts_come_from_the_card(tmp_path):
    path = tmp_path / "net.onnx"
    assert onnx_training_facts(path) == {"prior_steps": 0, "prior_seconds": 0.0}
    path.with_suffix(".json").write_text(
        json.dumps({"total_train_steps": 7, "total_train_seconds": 3.5})
    )
    assert onnx_training_facts(path) == {"prior_steps": 7, "prior_seconds": 3.5}
    path.with_suffix(".json").write_text("[1, 2]")
    with pytest.raises(OnnxWeightsError, match="net.json"):
        onnx_training_facts(path)


@pytest.mark.slow  # renders two houses (the shared tiny data set) and trains a few steps
def test_training_on_from_an_export_keeps_its_start_and_statistics(tiny_dataset, tmp_path):
    from objnav_mj.perception.dataset import load_spec
    from objnav_mj.perception.export import export_onnx
    from objnav_mj.perception.train import LAST

    tiny = dict(batch_size=8, lr=3e-2, width=8, holdout_houses=0, threads=1)
    first = train(tiny_dataset, tmp_path / "a", TrainConfig(epochs=8, **tiny), progress=False)
    onnx_path = tmp_path / "a.onnx"
    export_onnx(tmp_path / "a" / "best.pt", tiny_dataset, onnx_path)
    with pytest.raises(TrainError, match="freeze_bn"):
        train(tiny_dataset, tmp_path / "b", TrainConfig(epochs=1, init_from=str(onnx_path), **tiny))
    frozen = dict(tiny, epochs=1, lr=1e-3, freeze_bn=True)
    cfg = TrainConfig(init_from=str(onnx_path), **frozen)
    train(tiny_dataset, tmp_path / "c", cfg, progress=False)
    pt = TrainConfig(init_from=str(tmp_path / "a" / "best.pt"), **frozen)
    train(tiny_dataset, tmp_path / "d", pt, progress=False)
    ckpt = torch.load(tmp_path / "c" / LAST, weights_only=False)
    from_pt = torch.load(tmp_path / "d" / LAST, weights_only=False)["state"]["losses"]
    # the export starts the same net as its checkpoint: the same losses, step after step
    assert ckpt["state"]["losses"] == pytest.approx(from_pt, rel=1e-3)
    assert ckpt["state"]["prior_steps"] == first["steps"]
    means = [v for k, v in ckpt["model"].items() if k.endswith("running_mean")]
    assert means and all(float(v.abs().max()) == 0.0 for v in means)  # statistics frozen
    card = export_onnx(tmp_path / "c" / "best.pt", tiny_dataset, tmp_path / "c.onnx")
    assert card["total_train_steps"] == card["train_steps"] + first["steps"]
    assert card["labels"] == list(load_spec(tiny_dataset).labels)


def test_deployed_probability_is_the_softmax_of_the_best_class(tmp_path):
    """The graph's 1 / sum(exp(logits - best)) is the best class's softmax probability, and its
    label the arg max, in torch and in onnxruntime alike."""
    net = _randomised("unet", 8, seed=3)
    rgb, depth = _inputs(4)
    with torch.no_grad():
        x = torch.from_numpy(network_input(rgb, depth))  # the agent's own normalisation
        want_conf, want_label = torch.softmax(net(x), dim=1).max(dim=1)
        label, conf = DeployedNet(net)(torch.from_numpy(rgb), torch.from_numpy(depth))
    assert np.abs(conf.numpy() - want_conf.numpy()).max() < 1e-6
    assert np.array_equal(label.numpy(), want_label.numpy().astype(np.uint8))
    path = tmp_path / "net.onnx"
    _export(net, path)
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    ort_label, ort_conf = sess.run(None, {"rgb": rgb, "depth": depth})
    assert np.abs(ort_conf - want_conf.numpy()).max() < 1e-5
    assert (ort_label == want_label.numpy()).mean() > 0.999
