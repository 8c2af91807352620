"""Writing answers in the paper's Full-CoT response format (used by the offline backends).

The offline backends write text, not numbers, so their answers go through the same parser
path as a real VLM's.
"""

from __future__ import annotations

import time

from objnav_mj.vlm.base import VLMReply, VLMRequest
from objnav_mj.vlm.prompts import target_name

ACTION_WORDS = {
    "forward": "Go forward",
    "backward": "Go backward",
    "turn_left": "Turn left",
    "turn_right": "Turn right",
}


def _yes_no(value: bool | None) -> str:
    return "Unknown" if value is None else ("Yes" if value else "No")


def full_cot_answer(
    target: str,
    room: str,
    room_reason: str,
    can_be_found: bool | None,
    can_reason: str,
    found: bool | None,
    action: str,
    action_reason: str,
    scores: dict[str, float] | None,
) -> str:
    """The Full-CoT listing's response structure; `scores=None` leaves the scores out."""
    name = target_name(target)
    lines = [
        f"1. **Part of the House**: {room[:1].upper() + room[1:]}",
        f"- Reasoning: {room_reason}",
        f"2. **Can a {name} Be Found Here?**: {_yes_no(can_be_found)}",
        f"- Reasoning: {can_reason}",
        f"3. **Have You Found the {name}?**: {_yes_no(found)}",
        f"4. **Recommended Action**: {ACTION_WORDS.get(action, action)}",
        f"- Reasoning: {action_reason}",
    ]
    if scores is not None:
        lines.append("5. **Probability Scores for Each Action**:")
        for key in ("forward", "backward", "turn_right", "turn_left"):
            lines.append(f"- {ACTION_WORDS[key]}: {scores[key]:.2f}")
    return "\n".join(lines) + "\n"


def word_count(text: str) -> int:
    """Token figure the offline backends report (whitespace words, not model tokens)."""
    return len(text.split())


def text_reply(request: VLMRequest, text: str, t0: float, backend: str, model: str) -> VLMReply:
    """An offline backend's reply: its text, the time since `t0` (perf_counter) and whitespace
    word counts as token figures; one place, so every offline backend reports them alike."""
    return VLMReply(
        text=text,
        latency_s=time.perf_counter() - t0,
        prompt_tokens=word_count(request.prompt),
        completion_tokens=word_count(text),
        backend=backend,
        model=model,
    )
