"""Read a VLM's free-text answer into scores the value map can use; never raises.

Real LLaVA outputs drift from the requested format: markdown bold and bullets, any case, short
forms (`F:0.8, B:0.2, L:0.0, R:0.0`), percents or 0-10 scales, fields in another order, prose
around everything, and recommended actions that disagree with the scores. The rules:

- Scores are read per action from `label <separator> value` pairs (`:`, `=`, `-`, `|`, `(`,
  `is`), inside the last "scores" section when there is one, else anywhere. Value forms: `0.8`,
  `.8`, `80%`, `8/10`, `[0.8]`, and the words high / medium / low / none.
- Scale: values with `%` are divided by 100, `a/b` by b; otherwise when the largest plain value
  is above 1 the response is on a 0-10 scale (<= 10) or 0-100 scale (<= 100). Results are
  clipped to [0, 1].
- Contradictions: scores win (they feed the value map); `recommended_action` keeps what the
  model wrote and `contradiction` is set.
- Fallback (`fallback_used=True`): some but not all four scores read -> the missing ones are 0.0
  (models leave out zero-score actions), `ok` stays True. No score read -> `ok=False`, and the
  scores come from the recommended action when one was read (that action 0.7, the others 0.1)
  else all 0.25.
"""

from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from objnav_mj.constants import SCORE_KEYS

logger = logging.getLogger(__name__)

MAX_TEXT_CHARS = 20_000
FALLBACK_RECOMMENDED = 0.7
FALLBACK_OTHER = 0.1
FALLBACK_UNIFORM = 0.25

ROOM_WORDS: tuple[tuple[str, str], ...] = (
    (r"living\s*-?\s*room|lounge|family\s+room|sitting\s+room", "living room"),
    (r"bed\s*room|sleeping\s+area", "bedroom"),
    (r"bath\s*room|restroom|washroom|toilet\s+room|lavatory", "bathroom"),
    (r"kitchen|kitchenette", "kitchen"),
    (r"dining\s*room|dining\s+area", "dining room"),
    (r"office|study", "office"),
    (r"corridor|hall\s*way|hallway|hall|passage|entryway|entrance|foyer", "corridor"),
)

_NUM = r"(?:\d{1,3}(?:\.\d+)?|\.\d+)"
_WORD_SCORES = {
    "very high": 0.9,
    "high": 0.8,
    "medium": 0.5,
    "moderate": 0.5,
    "low": 0.2,
    "very low": 0.1,
    "none": 0.0,
    "zero": 0.0,
}
# Longest labels first so "turn left" wins over "left" at the same position.
_W = r"[\s_-]+"
_LABELS: dict[str, str] = {
    "forward": rf"(?:go(?:ing)?|move|moving){_W}forwards?|forwards?|go{_W}straight|"
    r"straight(?:\s+ahead)?|ahead|\bf\b",
    "backward": rf"(?:go(?:ing)?|move|moving){_W}backwards?|go{_W}back|backwards?|"
    rf"turn{_W}around|\bback\b|\bb\b",
    "turn_left": rf"(?:turn(?:ing)?|rotate|go){_W}left|\bleft(?:{_W}turn)?\b|\bl\b",
    "turn_right": rf"(?:turn(?:ing)?|rotate|go){_W}right|\bright(?:{_W}turn)?\b|\br\b",
}
_SEP = (
    r"(?P<sep>[\s\"'`*_)]*(?:[:=|(\[]|->|=>|[-\u2013\u2014\u2192]|\bis\b|\bat\b)[\s\"'`*_:=(\[]*"
    r"|[ \t]+)"
)
_SCORE_WORD = r"(?:(?:probability|prob\.?|score|confidence|likelihood)(?:\s+of)?[\s:=]*)?"
_VALUE = (
    rf"(?P<value>{_NUM}\s*(?:%|/\s*\d{{1,3}}(?:\.\d+)?)?|"
    r"very\s+high|very\s+low|high|medium|moderate|low|none|zero)(?![\w.]*\d)"
)
_SCORE_RE = re.compile(
    "(?P<label>"
    + "|".join(f"(?P<{k}>{v})" for k, v in _LABELS.items())
    + ")"
    + _SEP
    + _SCORE_WORD
    + _VALUE,
    re.IGNORECASE,
)
_SECTION_RE = re.compile(
    r"(?:probability\s+scores?|action\s+scores?|\bscores?\b|probabilities)[^\n:]{0,80}[:\n]",
    re.IGNORECASE,
)
_ACTION_PHRASES: tuple[tuple[str, str], ...] = (
    (
        r"turn(?:ing)?\s+around|go(?:ing)?\s+backwards?|move\s+backwards?|go\s+back|backwards?|"
        r"\bback\b",
        "backward",
    ),
    (r"turn(?:ing)?\s+left|rotate\s+left|go\s+left|\bleft\b", "turn_left"),
    (r"turn(?:ing)?\s+right|rotate\s+right|go\s+right|\bright\b", "turn_right"),
    (
        r"go(?:ing)?\s+forwards?|move\s+forwards?|moving\s+forwards?|forwards?|straight|ahead|"
        r"continue",
        "forward",
    ),
    (r"\bstop\b", "stop"),
)
_VALUE_TOKEN_RE = re.compile(rf"({_NUM})\s*(%|/\s*(\d{{1,3}}(?:\.\d+)?))?$")
_YES = re.compile(r"^(?:yes|y|true|likely|very likely|possibly|probably|high|medium|moderate)\b")
_NO = re.compile(r"^(?:no|n|false|not|unlikely|very unlikely|low|none|impossible)\b")


@dataclass
class ParsedAnswer:
    """What could be read from one response. `scores` is always complete (fallback applied)."""

    room_type: str | None = None
    can_be_found: bool | None = None
    found: bool | None = None
    recommended_action: str | None = None
    scores: dict[str, float | None] = field(default_factory=dict)
    ok: bool = False
    fallback_used: bool = True
    raw_scores: dict[str, float | None] = field(default_factory=dict)
    scale: str = "unit"
    contradiction: bool = False
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """JSON-able form stored in exchange records (what `asdict` gives: the fields in order,
        the dicts and the list copied; their items are plain values, so a shallow copy is the
        whole copy, at a fraction of `asdict`'s cost once a step)."""
        return {
            "room_type": self.room_type,
            "can_be_found": self.can_be_found,
            "found": self.found,
            "recommended_action": self.recommended_action,
            "scores": dict(self.scores),
            "ok": self.ok,
            "fallback_used": self.fallback_used,
            "raw_scores": dict(self.raw_scores),
            "scale": self.scale,
            "contradiction": self.contradiction,
            "notes": list(self.notes),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ParsedAnswer:
        """Inverse of to_dict (unknown keys ignored)."""
        known = {f for f in cls.__dataclass_fields__}
        return cls(**{k: v for k, v in data.items() if k in known})

    def best_action(self) -> str:
        """Highest-scoring action (ties broken in SCORE_KEYS order)."""
        return max(SCORE_KEYS, key=lambda a: (self.scores.get(a) or 0.0, -SCORE_KEYS.index(a)))


def _normalise(text: str) -> str:
    """Drop markdown emphasis, headings and fancy dashes; keep line structure."""
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    text = text.replace("\u2013", "-").replace("\u2014", "-").replace("\u2212", "-")
    text = text.replace("\u00a0", " ")
    text = re.sub(r"\*\*|__|`+", "", text)
    text = re.sub(r"(?m)^\s*#{1,6}\s*", "", text)
    text = re.sub(r"(?m)^\s*(?:[*\u2022+]|-(?!\d))\s+", "- ", text)
    return text


def _value_of(raw: str) -> tuple[float, str] | None:
    """A score token -> (number, kind) with kind in plain / percent / fraction / word."""
    raw = raw.strip().lower()
    if raw in _WORD_SCORES or re.sub(r"\s+", " ", raw) in _WORD_SCORES:
        return _WORD_SCORES[re.sub(r"\s+", " ", raw)], "word"
    m = _VALUE_TOKEN_RE.match(raw)
    if not m:
        return None
    value = float(m.group(1))
    if m.group(2) == "%":
        return value / 100.0, "percent"
    if m.group(3) is not None:
        denom = float(m.group(3))
        return (value / denom if denom > 0 else math.nan), "fraction"
    return value, "plain"


def _scores_in(region: str) -> dict[str, tuple[float, str]]:
    """First value per action in a region of text."""
    found: dict[str, tuple[float, str]] = {}
    for m in _SCORE_RE.finditer(region):
        action = next(k for k in SCORE_KEYS if m.group(k) is not None)
        if action in found:
            continue
        parsed = _value_of(m.group("value"))
        if parsed is None or math.isnan(parsed[0]):
            continue
        if not m.group("sep").strip() and not re.search(r"[.%/]", m.group("value")):
            continue  # "go forward 2 steps": a bare integer needs a real separator
        found[action] = parsed
        if len(found) == len(SCORE_KEYS):
            break
    return found


def _read_scores(text: str) -> tuple[dict[str, float], str]:
    """Per-action scores from the scores section (or the whole text), and the scale used.

    Regions are tried from the last "scores" header backwards, then the whole text; the first
    region with all four wins, else the one with the most (later ones on ties).
    """
    starts = [m.start() for m in _SECTION_RE.finditer(text)][-8:]
    best: dict[str, tuple[float, str]] = {}
    for start in [*reversed(starts), 0]:
        found = _scores_in(text[start:])
        if len(found) > len(best):
            best = found
        if len(best) == len(SCORE_KEYS):
            break
    if not best:
        return {}, "unit"
    plain = [v for v, kind in best.values() if kind == "plain"]
    divisor, scale = 1.0, "unit"
    if plain and max(plain) > 1.0:
        divisor, scale = (10.0, "0-10") if max(plain) <= 10.0 else (100.0, "0-100")
    elif any(kind == "percent" for _, kind in best.values()):
        scale = "percent"
    out: dict[str, float] = {}
    for action, (value, kind) in best.items():
        if kind == "plain":
            value /= divisor
        out[action] = float(min(1.0, max(0.0, value)))
    return out, scale


def _action_in(phrase: str) -> str | None:
    """First action named in a phrase ("Go forward", "turn LEFT towards the door")."""
    best: tuple[int, str] | None = None
    for pattern, action in _ACTION_PHRASES:
        m = re.search(pattern, phrase, re.IGNORECASE)
        if m and (best is None or m.start() < best[0]):
            best = (m.start(), action)
    return best[1] if best else None


def _field_value(text: str, label: str) -> str | None:
    """The text after `label ... :` up to the end of the line (or the next line if empty);
    else, for a heading-style label alone on its line, the next line."""
    inline, heading = _field_patterns(label)
    m = inline.search(text)
    if m:
        value = m.group(1).strip(" \t*_\"'[]")
        if not value and m.group(2):
            value = m.group(2).strip(" \t*_\"'[]")
        if value:
            return value
    m = heading.search(text)
    if m:
        return m.group(1).strip(" \t*_\"'[]") or None
    return None


@lru_cache(maxsize=64)
def _field_patterns(label: str) -> tuple[re.Pattern[str], re.Pattern[str]]:
    """`_field_value`'s two patterns for a label (`label: value`, and a heading line followed
    by its value), compiled once per label."""
    inline = re.compile(
        rf"(?:{label})[^\n:]{{0,60}}?(?:\?\s*:?|:|\s-\s)[ \t]*([^\n]*)"
        r"(?:\n[ \t]*-?[ \t]*([^\n]*))?",
        re.IGNORECASE,
    )
    heading = re.compile(
        rf"(?m:^[ \t\d.)\-]*(?:{label})[^\n:?]{{0,60}}\??[ \t]*\n[ \t]*-?[ \t]*([^\n]+))",
        re.IGNORECASE,
    )
    return inline, heading


def _yes_no(value: str | None) -> bool | None:
    if value is None:
        return None
    v = value.strip(" -:.*_\"'[]").lower()
    if _NO.match(v):
        return False
    if _YES.match(v):
        return True
    return None


def _room_word(text: str) -> str | None:
    """The room type named earliest in a phrase ("hallway leading to a kitchen" -> corridor)."""
    best: tuple[int, str] | None = None
    for pattern, room in ROOM_WORDS:
        m = re.search(pattern, text, re.IGNORECASE)
        if m and (best is None or m.start() < best[0]):
            best = (m.start(), room)
    return best[1] if best else None


def _room(value: str | None, text: str) -> str | None:
    """Canonical room name from a labelled value, else from prose ("looks like a bathroom")."""
    if value:
        room = _room_word(value)
        if room:
            return room
    for m in re.finditer(
        r"\b(?:in|inside|entering|enter|like|be|is)\s+(?:a|an|the)\s+([a-z\- ]{3,30})",
        text,
        re.IGNORECASE,
    ):
        room = _room_word(m.group(1))
        if room:
            return room
    if value:
        cleaned = re.split(r"[.;,(]", value)[0].strip().lower()
        return cleaned[:40] or None
    return None


def _recommended(text: str) -> str | None:
    """Recommended action: a labelled field, else prose ("the best action is to turn right")."""
    value = _field_value(
        text, r"(?:recommended|best|next|suggested|chosen)\s+(?:next\s+)?(?:navigation\s+)?action"
    )
    if value:
        action = _action_in(value)
        if action:
            return action
    m = re.search(
        r"(?:best|most\s+logical|recommended|next)\s+(?:next\s+)?action[^.\n]{0,60}?"
        r"\b(?:is|would\s+be)\s+(?:to\s+)?([^.\n]{1,40})"
        r"|\b(?:should|recommend(?:ed)?|suggest(?:ed)?)\s+(?:to\s+|that\s+the\s+robot\s+)?"
        r"((?:go|move|turn|continu|rotat)\w*[^.\n]{0,30})",
        text,
        re.IGNORECASE,
    )
    if m:
        action = _action_in(m.group(1) or m.group(2))
        if action:
            return action
    value = _field_value(text, r"(?m:^[ \t\d.)\-]*action\b)(?!\s*scores?)")
    return _action_in(value) if value else None


def _parse(text: str) -> ParsedAnswer:
    norm = _normalise(text[:MAX_TEXT_CHARS])
    answer = ParsedAnswer()
    answer.room_type = _room(
        _field_value(
            norm,
            r"part\s+of\s+the\s+house|area\s+type|room\s+type|type\s+of\s+room|\broom\b|"
            r"\blocation\b|\barea\b|\bscene\b",
        ),
        norm,
    )
    answer.can_be_found = _yes_no(
        _field_value(norm, r"be\s+found\s+here|found\s+in\s+this|likelihood|\blikely\b")
    )
    answer.found = _yes_no(
        _field_value(
            norm,
            r"have\s+you\s+found|(?:target|object)\s+(?:found|visible)|"
            r"is\s+there\s+an?\s+[^\n?]{1,30}\s+in\s+the\s+current\s+scene|"
            r"(?m:^[ \t\d.)\-]*found\b)",
        )
    )
    answer.recommended_action = _recommended(norm)
    read, scale = _read_scores(norm)
    answer.raw_scores = {a: read.get(a) for a in SCORE_KEYS}
    answer.scale = scale
    if len(read) == len(SCORE_KEYS):
        answer.scores = {a: read[a] for a in SCORE_KEYS}
        answer.ok, answer.fallback_used = True, False
    elif read:
        answer.scores = {a: read.get(a, 0.0) for a in SCORE_KEYS}
        answer.ok, answer.fallback_used = True, True
        answer.notes.append(f"missing scores set to 0: {[a for a in SCORE_KEYS if a not in read]}")
    else:
        answer.ok, answer.fallback_used = False, True
        rec = answer.recommended_action
        if rec in SCORE_KEYS:
            answer.scores = {
                a: FALLBACK_RECOMMENDED if a == rec else FALLBACK_OTHER for a in SCORE_KEYS
            }
            answer.notes.append("no scores: fallback from recommended action")
        else:
            answer.scores = {a: FALLBACK_UNIFORM for a in SCORE_KEYS}
            answer.notes.append("no scores: uniform fallback")
    rec = answer.recommended_action
    if answer.ok and rec in SCORE_KEYS:
        top = max(answer.scores.values())
        answer.contradiction = top > 0 and (answer.scores[rec] or 0.0) < top
    return answer


def parse_response(text: object) -> ParsedAnswer:
    """Parse one response (str, bytes or anything else); never raises."""
    try:
        if isinstance(text, bytes):
            text = text.decode("utf-8", errors="replace")
        if not isinstance(text, str):
            text = "" if text is None else str(text)
        return _parse(text)
    except Exception as exc:  # the parser must never take the agent down
        logger.warning("parse_response failed (%s); using the uniform fallback", exc)
        answer = ParsedAnswer(scores={a: FALLBACK_UNIFORM for a in SCORE_KEYS})
        answer.raw_scores = {a: None for a in SCORE_KEYS}
        answer.notes.append(f"parser error: {type(exc).__name__}")
        return answer
