"""Local transformers LLaVA-NeXT (LLaVA-1.6): `LlavaNextForConditionalGeneration` + processor.

torch and transformers are imported when the backend is made, never by the rest of the layer.
Greedy decoding (do_sample=False) so the same inputs give the same text.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from objnav_mj.vlm.backends.openai_backend import COMBINED_NOTE
from objnav_mj.vlm.base import VLMError, VLMReply, VLMRequest
from objnav_mj.vlm.map_image import combine_side_by_side

# Mistral-instruct style, what llava-v1.6-mistral-7b-hf expects, used when the processor
# carries no chat template.
FALLBACK_TEMPLATE = "[INST] {images}{prompt} [/INST]"


class HFBackend:
    """A LLaVA-NeXT checkpoint from a local directory (or the Hugging Face cache)."""

    name = "hf"
    reads_images = True

    def __init__(
        self,
        model_path: Path | str,
        device: str = "cpu",
        dtype: str = "auto",
        max_tokens: int = 512,
        seed: int = 0,
        combine_images: bool = False,
    ) -> None:
        try:
            import torch
            from transformers import AutoProcessor, LlavaNextForConditionalGeneration
        except ImportError as exc:
            raise VLMError(
                f"backend 'hf' needs torch and transformers (pip install 'objnav-mj[hf]'): {exc}"
            ) from exc
        self._torch = torch
        self.model = str(model_path)
        self.device = device
        self.max_tokens = int(max_tokens)
        self.seed = int(seed)
        self.combine_images = combine_images
        torch_dtype: Any = "auto" if dtype == "auto" else getattr(torch, dtype)
        try:
            self.processor = AutoProcessor.from_pretrained(str(model_path))
            self.net = LlavaNextForConditionalGeneration.from_pretrained(
                str(model_path), dtype=torch_dtype
            ).to(device)
        except (OSError, ValueError) as exc:
            raise VLMError(f"cannot load LLaVA-NeXT from {model_path}: {exc}") from exc
        self.net.eval()

    def _text(self, prompt: str, n_images: int) -> str:
        tokenizer = getattr(self.processor, "tokenizer", None)
        template = getattr(self.processor, "chat_template", None) or getattr(
            tokenizer, "chat_template", None
        )
        if template:
            content: list[dict[str, Any]] = [{"type": "image"} for _ in range(n_images)]
            content.append({"type": "text", "text": prompt})
            return self.processor.apply_chat_template(
                [{"role": "user", "content": content}], add_generation_prompt=True
            )
        image_token = getattr(self.processor, "image_token", "<image>")
        return FALLBACK_TEMPLATE.format(images=f"{image_token}\n" * n_images, prompt=prompt)

    def complete(self, request: VLMRequest) -> VLMReply:
        """Greedy generate, decode only the new tokens."""
        torch = self._torch
        from PIL import Image

        images = list(request.images)
        prompt = request.prompt
        if self.combine_images and len(images) > 1:
            images = [combine_side_by_side(images)]
            prompt = COMBINED_NOTE + prompt
        pil = [Image.fromarray(im[..., :3]) for im in images]
        t0 = time.perf_counter()
        try:
            inputs = self.processor(
                images=pil or None, text=self._text(prompt, len(pil)), return_tensors="pt"
            ).to(self.device)
            inputs = inputs.to(self.net.dtype)  # floating tensors only (pixel_values)
            torch.manual_seed(self.seed)
            with torch.inference_mode():
                out = self.net.generate(**inputs, max_new_tokens=self.max_tokens, do_sample=False)
        except (RuntimeError, ValueError) as exc:
            raise VLMError(f"hf generate failed with {self.model}: {exc}") from exc
        n_in = int(inputs["input_ids"].shape[1])
        new = out[0, n_in:]
        text = self.processor.tokenizer.decode(new, skip_special_tokens=True)
        return VLMReply(
            text=text,
            latency_s=time.perf_counter() - t0,
            prompt_tokens=n_in,
            completion_tokens=int(new.shape[0]),
            backend=self.name,
            model=self.model,
        )
