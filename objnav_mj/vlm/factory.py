"""make_backend: a VLMConfig -> the backend object it names (modules imported on demand)."""

from __future__ import annotations

from objnav_mj.vlm.base import VLMBackend, VLMError
from objnav_mj.vlm.config import VLMConfig


def make_backend(config: VLMConfig) -> VLMBackend:
    """Build the configured backend; VLMError naming the missing field when it cannot."""
    if config.backend == "prior":
        from objnav_mj.vlm.backends.prior import CooccurrenceTable, PriorBackend

        return PriorBackend(
            seed=config.seed,
            room_error=config.prior_room_error,
            can_be_found_error=config.prior_can_be_found_error,
            found_error=config.prior_found_error,
            score_noise=config.prior_score_noise,
            format_error=config.prior_format_error,
            table=CooccurrenceTable.load(config.prior_table),
        )
    if config.backend == "uniform":
        from objnav_mj.vlm.backends.uniform import UniformBackend

        return UniformBackend()
    if config.backend == "openai":
        from objnav_mj.vlm.backends.openai_backend import OpenAIBackend

        return OpenAIBackend(config)
    if config.backend == "hf":
        if config.hf_model_path is None:
            raise VLMError("backend 'hf' needs vlm.hf_model_path (a local LLaVA-NeXT directory)")
        from objnav_mj.vlm.backends.hf import HFBackend

        return HFBackend(
            config.hf_model_path,
            device=config.device,
            dtype=config.dtype,
            max_tokens=config.max_tokens,
            seed=config.seed,
            combine_images=config.combine_images,
        )
    if config.backend == "replay":
        if config.replay_log is None:
            raise VLMError("backend 'replay' needs vlm.replay_log (an exchange log file or dir)")
        from objnav_mj.vlm.backends.replay import ReplayBackend

        return ReplayBackend(config.replay_log)
    raise VLMError(f"vlm.backend {config.backend!r} unknown")
