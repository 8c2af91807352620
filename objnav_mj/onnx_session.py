"""onnxruntime session options pinned to what changes a network's arithmetic.

A network's floats should not depend on the machine more than the kernels force: one thread
(no split of a reduction between threads), sequential execution, and ORT_ENABLE_EXTENDED
(fusions that keep the arithmetic) rather than ORT_ENABLE_ALL, whose layout transforms pick
blocked convolution kernels by the CPU's vector width and so sum in another order on an
AVX-512 machine than on an AVX2 one. The learned detector, the learned scorer and the frontier
prior use it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


def card_path_for(model_path: Path) -> Path:
    """A model's card sits next to it: detector.onnx -> detector.json (every exported model)."""
    return Path(model_path).with_suffix(".json")


def pinned_session_options(num_threads: int = 1) -> Any:  # noqa: ANN401 - ort.SessionOptions
    """SessionOptions with the threads, execution mode and graph optimisation level fixed."""
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = int(num_threads)
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_EXTENDED
    opts.use_deterministic_compute = True
    return opts
