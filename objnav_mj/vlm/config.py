"""Configuration of the VLM layer: which backend answers and how it is reached."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from objnav_mj.variants import VLM_BACKENDS

BackendName = Literal[tuple(VLM_BACKENDS)]  # type: ignore[valid-type]  # objnav_mj/variants.py


class VLMConfig(BaseModel):
    """One backend's settings; unused fields are ignored by the other backends.

    The `prior_*` error rates make the offline scorer imperfect on purpose, so that a run on
    it does not look like an oracle (see docs/vlm.md for what each one flips).
    """

    model_config = ConfigDict(extra="forbid")

    backend: BackendName = next(iter(VLM_BACKENDS))
    # openai-compatible servers (vLLM, SGLang, llama.cpp, Ollama /v1, objnav-bench serve-vlm)
    base_url: str = "http://127.0.0.1:8000/v1"
    model: str = "llava-hf/llava-v1.6-mistral-7b-hf"
    api_key: str = "EMPTY"
    timeout_s: float = Field(60.0, gt=0)
    deadline_s: float = Field(
        90.0, gt=0, description="one call in total, retries and backoff included"
    )
    max_retries: int = Field(2, ge=0, le=100)
    retry_backoff_s: float = Field(0.5, ge=0)
    seed: int = 0
    max_tokens: int = Field(512, ge=1, le=65_536)
    temperature: float = Field(0.0, ge=0)
    combine_images: bool = False
    image_format: Literal["png", "jpeg"] = "png"
    send_context: bool = False
    always_build_images: bool = Field(
        False,
        description="build and hash the egocentric and map images even for a backend that "
        "reads none (prior, uniform), so a video or replay of the run can check them",
    )
    # local transformers LLaVA-NeXT
    hf_model_path: Path | None = None
    device: str = "cpu"
    dtype: Literal["auto", "float32", "float16", "bfloat16"] = "auto"
    # offline prior scorer (probabilities per call; 0 = never)
    prior_room_error: float = Field(0.10, ge=0, le=1)
    prior_can_be_found_error: float = Field(0.05, ge=0, le=1)
    prior_found_error: float = Field(0.05, ge=0, le=1)
    prior_score_noise: float = Field(0.05, ge=0, le=1)
    prior_format_error: float = Field(0.02, ge=0, le=1)
    prior_table: Path | None = None
    # privileged oracle backends (oracle, oracle_rooms): a quality dial, 0 = pure oracle
    oracle_noise: float = Field(
        0.0, ge=0, le=1, description="mix of seeded uniform noise into the oracle's scores"
    )
    # replay
    replay_log: Path | None = None
