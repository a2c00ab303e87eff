"""Reading model outputs back into choices, leniently: small models rarely answer in format.

Every parser returns a :class:`Parsed`: the value, whether it had to be repaired (a JSON with
single quotes, a subtask named loosely, a cell next to the listed ones) and, when nothing usable
was found, a ``failure`` reason with the raw text kept. Parsers never raise on model text, so a
bad answer costs one decision, never a run: numbers too big for an int (``1e400``, ``Infinity``,
a 5,000-digit literal) and JSON nested deeper than :data:`MAX_JSON_DEPTH` read as no value.

Every parser looks only at the first :data:`MAX_OUTPUT_CHARS` characters of an output (the rest
is kept in ``raw``) and runs in time linear in what it reads, so a runaway generation costs
milliseconds, not seconds.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from overcooked_pz.constants import Pos
from overcooked_pz.tasks import Subtask

T = TypeVar("T")
Side = str  # "robot" or "human"
MAX_OUTPUT_CHARS = 16_384
"""Parsers read this many characters of an output: answers are a line or a small JSON object."""
MAX_JSON_DEPTH = 64
"""Deeper JSON nesting is refused before :func:`json.loads` (whose recursion it would exhaust)."""
MAX_INT_DIGITS = 18
"""Longer digit runs are not numbers a parser wants (and ``int()`` refuses 4,300 digits)."""
_INT = re.compile(r"-?\d+")
_CELL = re.compile(r"[\[(]\s*(-?\d+)\s*[,; ]\s*(-?\d+)\s*[\])]")
_YES = frozenset({"yes", "y", "true", "adapt", "conflict", "collide", "collision"})
_NO = frozenset({"no", "n", "false", "none", "nothing"})
_ROBOT_WORDS = ("you", "robot", "self", "me", "myself", "blue")
_HUMAN_WORDS = ("human", "partner", "other", "green")


@dataclass(frozen=True)
class Parsed(Generic[T]):
    """A parser's answer: ``value`` (None on failure), ``repaired`` and ``failure`` with ``raw``."""

    value: T | None
    raw: str
    repaired: bool = False
    failure: str | None = None

    @property
    def ok(self) -> bool:
        return self.failure is None and self.value is not None


def fail(raw: str, reason: str) -> Parsed[Any]:
    return Parsed(None, raw, False, reason)


# ------------------------------------------------------------------ JSON


def _capped(text: str) -> str:
    return text[:MAX_OUTPUT_CHARS]


def as_int(value: Any) -> int | None:
    """``value`` as a small int, or None: bools, non-finite floats, long digit runs and other
    types are no number (``int()`` would raise OverflowError or ValueError on some of them)."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, int):
        return value if value.bit_length() < 63 else None
    if isinstance(value, float):
        return int(value) if math.isfinite(value) and abs(value) < 2**62 else None
    if isinstance(value, str):
        digits = value.strip()
        if len(digits.lstrip("+-")) > MAX_INT_DIGITS:
            return None
        try:
            return int(digits)
        except ValueError:
            return None
    return None


def _ints(text: str) -> list[int]:
    """Every (short) integer in ``text``, in order."""
    return [k for m in _INT.findall(text) if (k := as_int(m)) is not None]


def _balanced(text: str) -> str | None:
    """The first ``{...}`` with balanced braces (quotes respected), or an unclosed tail closed;
    None when there is no ``{`` or its brackets nest deeper than :data:`MAX_JSON_DEPTH`."""
    start = text.find("{")
    if start < 0:
        return None
    depth, nesting, quote, escaped = 0, 0, "", False
    for i in range(start, len(text)):
        ch = text[i]
        if quote:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == quote:
                quote = ""
            continue
        if ch in "\"'":
            quote = ch
        elif ch in "{[":
            nesting += 1
            if nesting > MAX_JSON_DEPTH:
                return None
            if ch == "{":
                depth += 1
        elif ch in "}]":
            nesting = max(0, nesting - 1)
            if ch == "}":
                depth -= 1
                if depth == 0:
                    return text[start : i + 1]
    return text[start:] + "}" * max(depth, 1)


_KEY_START = re.compile(r"[A-Za-z_]")
_KEY_BODY = re.compile(r"[\w ]*")
_SPACE = re.compile(r"\s*")
_WORDS_JSON = {"True": "true", "False": "false", "None": "null"}
_PY_WORD = re.compile(r"\b(?:True|False|None)\b")


def _repair_json(blob: str) -> str:
    """Python-ish JSON made JSON, in one left-to-right pass (linear time): single-quoted strings
    double-quoted, bare keys quoted, trailing commas dropped, True/False/None spelled as JSON."""
    out: list[str] = []
    i, n = 0, len(blob)
    after_open = False  # the last significant character was ``{`` or ``,``: a key may start here
    while i < n:
        ch = blob[i]
        if ch == '"':  # a JSON string, copied as is
            j = i + 1
            while j < n and blob[j] != '"':
                j += 2 if blob[j] == "\\" else 1
            out.append(blob[i : j + 1])
            i, after_open = j + 1, False
        elif ch == "'" and not (i and (blob[i - 1].isalnum() or blob[i - 1] in '_"')):
            j = blob.find("'", i + 1)
            if j < 0:  # no closing quote: left as it is
                out.append(blob[i:])
                break
            out.append(json.dumps(blob[i + 1 : j]))
            i, after_open = j + 1, False
        elif ch == "," and blob[(nxt := _SPACE.match(blob, i + 1).end()) : nxt + 1] in ("}", "]"):
            i += 1  # a trailing comma
        elif _KEY_START.match(ch):
            end = _KEY_BODY.match(blob, i).end()
            word = blob[i:end].rstrip()
            colon = _SPACE.match(blob, end).end()
            if after_open and colon < n and blob[colon] == ":":
                out.append(json.dumps(word))
                i = colon
            else:
                out.append(_PY_WORD.sub(lambda m: _WORDS_JSON[m.group()], blob[i:end]))
                i = end
            after_open = False
        else:
            out.append(ch)
            if not ch.isspace():
                after_open = ch in "{,"
            i += 1
    return "".join(out)


def extract_json(text: str) -> Parsed[dict[str, Any]]:
    """The first JSON object in ``text`` (in a code fence or prose), repaired if needed."""
    blob = _balanced(_capped(text))
    if blob is None:
        return fail(text, "no JSON object in the output (or nested too deep)")
    for candidate, repaired in ((blob, False), (_repair_json(blob), True)):
        try:
            value = json.loads(candidate)
        except (ValueError, RecursionError):  # JSONDecodeError, or an int past the digit limit
            continue
        if isinstance(value, dict):
            return Parsed(value, text, repaired)
    return fail(text, "unparsable JSON object")


# ------------------------------------------------------------------ simple answers


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z]+", text.lower())


def parse_yes_no(text: str) -> Parsed[bool]:
    """The first yes/no-like word of the answer."""
    for word in _words(_capped(text)):
        if word in _YES:
            return Parsed(True, text, word not in ("yes",))
        if word in _NO:
            return Parsed(False, text, word not in ("no",))
    return fail(text, "no yes/no in the output")


def parse_choice(text: str, n: int) -> Parsed[int]:
    """The first number in ``1..n`` (a 0-based index); JSON ``{"option": N}`` is read first."""
    data = extract_json(text)
    if data.ok and data.value is not None:
        for key in ("option", "choice", "plan", "answer", "number"):
            k = as_int(data.value.get(key))
            if k is not None and 1 <= k <= n:
                return Parsed(k - 1, text, data.repaired)
    numbers = _ints(_capped(text))
    for k in numbers:
        if 1 <= k <= n:
            return Parsed(k - 1, text, k != (numbers[0] if numbers else k))
    return fail(text, f"no option number in 1..{n}" + (f" (got {numbers[:3]})" if numbers else ""))


def parse_side(text: str) -> Side | None:
    """``robot`` or ``human`` from words like you/robot/me or human/partner (first one wins)."""
    for word in _words(_capped(text)):
        if word in _ROBOT_WORDS:
            return "robot"
        if word in _HUMAN_WORDS:
            return "human"
    return None


# ------------------------------------------------------------------ cells


def parse_cell(value: Any) -> Pos | None:
    """``[3, 2]``, ``(3, 2)``, ``"[3,2]"`` or ``{"x": 3, "y": 2}`` as a cell."""
    if isinstance(value, dict) and {"x", "y"} <= set(value):
        value = [value["x"], value["y"]]
    if isinstance(value, (list, tuple)) and len(value) == 2:
        x, y = as_int(value[0]), as_int(value[1])
        return None if x is None or y is None else (x, y)
    if isinstance(value, str):
        match = _CELL.search(_capped(value))
        if match:
            x, y = as_int(match.group(1)), as_int(match.group(2))
            return None if x is None or y is None else (x, y)
    return None


def nearest_cell(cell: Pos, options: Sequence[Pos]) -> tuple[Pos | None, bool]:
    """The listed cell closest to ``cell`` (Manhattan, ties in list order), and whether it moved."""
    if not options:
        return None, False
    best = min(options, key=lambda c: abs(c[0] - cell[0]) + abs(c[1] - cell[1]))
    return best, best != cell


# ------------------------------------------------------------------ subtasks


def match_subtask(subtask: Subtask, options: Sequence[Subtask]) -> tuple[Subtask | None, bool]:
    """``subtask`` matched to a listed one: exact, else the same kind at the nearest target."""
    if subtask in options:
        return subtask, False
    same = [o for o in options if o.kind == subtask.kind]
    if not same:
        return None, False
    if subtask.target is None:
        return same[0], True
    cell, _ = nearest_cell(subtask.target, [o.target for o in same if o.target is not None])
    return next((o for o in same if o.target == cell), same[0]), True


def parse_subtask(text: str, options: Sequence[Subtask]) -> Parsed[Subtask]:
    """A subtask named in free text (``"Pickup_Onion from [0,1]."``) matched to ``options``."""
    clean = _capped(text).strip().strip("\"'`").strip()
    try:
        named = Subtask.parse(clean)
    except ValueError:
        named = _find_subtask(clean)
        if named is None:
            return fail(text, "no subtask named in the output")
    matched, moved = match_subtask(named, options)
    if matched is None:
        return fail(text, f"{named} is not one of the valid subtasks")
    return Parsed(matched, text, moved or clean != str(named))


def _find_subtask(text: str) -> Subtask | None:
    """A subtask phrase anywhere in the text (the model wrapped it in words)."""
    lowered = " ".join(text.lower().replace("_", " ").split())
    for start in range(len(lowered)):
        if start and lowered[start - 1] != " ":
            continue
        try:
            return Subtask.parse(lowered[start : start + 60].split(".")[0])
        except ValueError:
            continue
    return None


def parse_subtask_answer(text: str, mine: Sequence[Subtask], theirs: Sequence[Subtask]) -> Parsed[tuple[Side, Subtask]]:
    """Who changes and to what: ``"you 2"``, ``"human 1"``, JSON ``{"adapting", "option"}`` or
    ``{"adapting", "subtask"}``, or a bare subtask phrase (the side whose list holds it)."""
    data = extract_json(text)
    if data.ok and data.value is not None:
        got = _subtask_from_json(data.value, text, mine, theirs)
        if got.ok:
            return Parsed(got.value, text, data.repaired or got.repaired)
    side = parse_side(text)
    numbers = _ints(_capped(text).split("(")[0])
    if side is not None and numbers:
        pool = mine if side == "robot" else theirs
        if 1 <= numbers[0] <= len(pool):
            return Parsed((side, pool[numbers[0] - 1]), text, False)
    for pool_side, pool in (("robot", mine), ("human", theirs)):
        if side not in (None, pool_side):
            continue
        named = parse_subtask(text, pool)
        if named.ok and named.value is not None:
            return Parsed((pool_side, named.value), text, True)
    return fail(text, "no side and subtask option in the output")


def _subtask_from_json(
    data: dict[str, Any], raw: str, mine: Sequence[Subtask], theirs: Sequence[Subtask]
) -> Parsed[tuple[Side, Subtask]]:
    side = parse_side(str(data.get("adapting") or data.get("agent") or data.get("who") or ""))
    if side is None:
        return fail(raw, "JSON without an adapting agent")
    pool = mine if side == "robot" else theirs
    option = data.get("option")
    if option is not None:
        choice = parse_choice(str(option), len(pool))
        if choice.ok and choice.value is not None:
            return Parsed((side, pool[choice.value]), raw)
    if data.get("subtask"):
        named = parse_subtask(str(data["subtask"]), pool)
        if named.ok and named.value is not None:
            return Parsed((side, named.value), raw, named.repaired)
    return fail(raw, "JSON without a usable option or subtask")


__all__ = [
    "MAX_JSON_DEPTH",
    "MAX_OUTPUT_CHARS",
    "Parsed",
    "as_int",
    "extract_json",
    "fail",
    "match_subtask",
    "nearest_cell",
    "parse_cell",
    "parse_choice",
    "parse_side",
    "parse_subtask",
    "parse_subtask_answer",
    "parse_yes_no",
]
