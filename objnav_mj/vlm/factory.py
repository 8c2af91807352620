"""make_backend: a VLMConfig -> the backend object it names, and each backend's builder.

Which names exist and which builder each uses is the table `objnav_mj.variants.VLM_BACKENDS`.
Each builder imports its backend's module only when called, so the `openai` client and torch
load only when they are used.
"""

from __future__ import annotations

from objnav_mj.variants import VLM_BACKENDS, load_factory
from objnav_mj.vlm.base import VLMBackend, VLMError
from objnav_mj.vlm.config import VLMConfig


def make_backend(config: VLMConfig) -> VLMBackend:
    """Build the configured backend; VLMError naming the missing field when it cannot."""
    entry = VLM_BACKENDS.get(config.backend)
    if entry is None:
        raise VLMError(f"vlm.backend {config.backend!r} unknown (known: {', '.join(VLM_BACKENDS)})")
    if entry.privileged:
        raise VLMError(
            f"vlm.backend {config.backend!r} is privileged (it answers from the episode's ground "
            "truth): only objnav-bench run builds it, for the episode it runs"
        )
    return load_factory(entry.builder)(config)


def build_prior(config: VLMConfig) -> VLMBackend:
    """The offline co-occurrence scorer with the configured error rates and table."""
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


def build_learned(config: VLMConfig) -> VLMBackend:
    """The learned offline scorer with the packaged ONNX model (docs/scorer.md)."""
    from objnav_mj.vlm.backends.learned import LearnedBackend

    return LearnedBackend()


def build_uniform(config: VLMConfig) -> VLMBackend:
    """Every action scores the same (a control without information)."""
    from objnav_mj.vlm.backends.uniform import UniformBackend

    return UniformBackend()


def build_openai(config: VLMConfig) -> VLMBackend:
    """Any OpenAI-compatible server at `config.base_url`."""
    from objnav_mj.vlm.backends.openai_backend import OpenAIBackend

    return OpenAIBackend(config)


def build_hf(config: VLMConfig) -> VLMBackend:
    """A local transformers LLaVA-NeXT at `config.hf_model_path`."""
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


def build_replay(config: VLMConfig) -> VLMBackend:
    """Answers read back from a recorded exchange log at `config.replay_log`."""
    if config.replay_log is None:
        raise VLMError("backend 'replay' needs vlm.replay_log (an exchange log file or dir)")
    from objnav_mj.vlm.backends.replay import ReplayBackend

    return ReplayBackend(config.replay_log)
