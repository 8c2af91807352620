"""Recover a trained net's weights from its exported ONNX graph, to train it further.

The committed detector ships as ONNX only (`objnav_mj/agent/data/detector.onnx`); its torch
checkpoint lived on the machine that trained it. The export folds every batch norm into the
conv before it, so the graph holds, per `conv_bn` block, one conv weight and a bias. Put back
into the net, that block's batch norm becomes the identity plus that bias (weight 1, running
mean 0, running variance 1 - eps): in eval mode the net computes exactly what the graph does.
Training it further needs the batch norms frozen (`TrainConfig.freeze_bn`), since batch
statistics would replace the folded ones.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from objnav_mj.errors import ObjnavError


class OnnxWeightsError(ObjnavError, ValueError):
    """An ONNX file whose convolutions do not fit the net they are loaded into."""


def _conv_tensors(path: Path) -> list[tuple[np.ndarray, np.ndarray | None]]:
    """(weight, bias or None) of every Conv node, in graph (= forward) order."""
    import onnx
    from onnx import numpy_helper

    try:
        graph = onnx.load(str(path)).graph
    except Exception as exc:  # protobuf raises its own DecodeError
        raise OnnxWeightsError(f"{path}: not a readable ONNX model ({exc})") from None
    init = {t.name: numpy_helper.to_array(t) for t in graph.initializer}
    convs = []
    for node in graph.node:
        if node.op_type != "Conv":
            continue
        if node.input[1] not in init:
            raise OnnxWeightsError(f"{path}: conv {node.name!r} has no constant weight")
        bias = init.get(node.input[2]) if len(node.input) > 2 else None
        convs.append((init[node.input[1]], bias))
    return convs


def _conv_blocks(model: nn.Module) -> list[tuple[nn.Conv2d, nn.BatchNorm2d | None]]:
    """Every conv of the net with the batch norm that follows it, in definition order (the
    nets here define their layers in the order forward uses them)."""
    mods = list(model.modules())
    blocks = []
    for i, m in enumerate(mods):
        if isinstance(m, nn.Conv2d):
            nxt = mods[i + 1] if i + 1 < len(mods) else None
            blocks.append((m, nxt if isinstance(nxt, nn.BatchNorm2d) else None))
    return blocks


def load_onnx_weights(model: nn.Module, path: Path) -> None:
    """Set `model`'s weights from an exported graph of the same architecture (in place)."""
    path = Path(path)
    convs = _conv_tensors(path)
    blocks = _conv_blocks(model)
    if len(convs) != len(blocks):
        raise OnnxWeightsError(
            f"{path}: {len(convs)} convolutions, the net has {len(blocks)} (another arch?)"
        )
    with torch.no_grad():
        for k, ((weight, bias), (conv, bn)) in enumerate(zip(convs, blocks, strict=True)):
            if tuple(weight.shape) != tuple(conv.weight.shape):
                raise OnnxWeightsError(
                    f"{path}: conv {k} has shape {tuple(weight.shape)}, the net's "
                    f"{tuple(conv.weight.shape)} (another width or label set?)"
                )
            conv.weight.copy_(torch.tensor(weight))
            shift = torch.zeros(weight.shape[0]) if bias is None else torch.tensor(bias)
            if bn is None:
                if conv.bias is None:
                    raise OnnxWeightsError(f"{path}: conv {k} has a bias the net lacks")
                conv.bias.copy_(shift)
                continue
            bn.weight.fill_(1.0)
            bn.bias.copy_(shift)
            bn.running_mean.zero_()
            bn.running_var.fill_(1.0 - bn.eps)


def onnx_training_facts(path: Path) -> dict[str, float]:
    """The training behind an exported model, from its card beside it (zeros without one)."""
    from objnav_mj.onnx_session import card_path_for

    card_path = card_path_for(Path(path))
    if not card_path.is_file():
        return {"prior_steps": 0, "prior_seconds": 0.0}
    try:
        card = json.loads(card_path.read_text())
        return {
            "prior_steps": int(card.get("total_train_steps", card.get("train_steps", 0))),
            "prior_seconds": float(card.get("total_train_seconds", card.get("train_seconds", 0))),
        }
    except (ValueError, TypeError, AttributeError) as exc:
        raise OnnxWeightsError(f"{card_path}: unreadable model card ({exc})") from None
