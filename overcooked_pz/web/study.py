"""The instruction-rating study: each frame's picture and the agent's instruction, rated 1-5 for
reasonability and consistency by each participant, and the paper's table of the ratings.

Frames come from the scenario module (:func:`overcooked_pz.adaptation.frame.load_frames`); the one
function :func:`frame_to_item` turns a frame into what the page shows, so a different source of
instructions (a MonTA run's outputs, via ``--instructions``) changes nothing else. Ratings live in
SQLite (table ``ratings``, one row per participant and item, a re-rating replaces the old one)
with the items shown (table ``items``), so the report needs only the database.

Participant ids are issued by the server (``/study`` redirects to one, signed with a secret kept in
the database, so ids survive a restart); a rating from an id the server did not issue is refused,
and one participant may post at most :data:`POSTS_PER_ITEM` ratings per item.
"""

from __future__ import annotations

import asyncio
import io
import json
import math
import re
import secrets
import sqlite3
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.errors import UserError
from overcooked_pz.tables import markdown_table

try:  # the report works without the web extra; only the server needs aiohttp
    from aiohttp import web
except ImportError:  # pragma: no cover - exercised only without the extra
    web = None  # type: ignore[assignment]
from overcooked_pz.web.recording import connect

SCALES = ("reasonability", "consistency")
"""The two 1-5 questions of the paper's study."""
QUESTIONS: Mapping[str, str] = {
    "reasonability": "How reasonable is this instruction in this situation?",
    "consistency": "How consistent is the instruction with the picture (does it refer to what is there)?",
}
PARTICIPANT_RE = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
ITEM_ID_RE = re.compile(r"^[A-Za-z0-9_.:-]{1,120}$")
MAX_BODY_BYTES = 4096
BODY_TIMEOUT_S = 5.0
"""A rating's body must arrive within this long (a trickled body cannot hold a connection)."""
POSTS_PER_ITEM = 3
"""Ratings one participant may post per item in one server run (re-rating is allowed, a flood not)."""

STUDY_SCHEMA = """
CREATE TABLE IF NOT EXISTS items (
    id TEXT PRIMARY KEY,
    position INTEGER NOT NULL,
    instruction TEXT NOT NULL,
    description TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS ratings (
    participant TEXT NOT NULL,
    item TEXT NOT NULL,
    reasonability INTEGER NOT NULL CHECK (reasonability BETWEEN 1 AND 5),
    consistency INTEGER NOT NULL CHECK (consistency BETWEEN 1 AND 5),
    wall_time REAL NOT NULL,
    PRIMARY KEY (participant, item)
);
CREATE TABLE IF NOT EXISTS meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
"""


@dataclass(frozen=True)
class StudyItem:
    """One screen of the study: a picture, the instruction to rate, and what the frame shows."""

    id: str
    image_png: bytes
    instruction: str
    description: str

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "instruction": self.instruction,
            "description": self.description,
            "image": f"/study/frames/{self.id}.png",
        }


# ----------------------------------------------------------------------------- items
def png_bytes(frame: Any) -> bytes:
    """The frame's kitchen drawn by the shared renderer, as PNG bytes."""
    from PIL import Image

    from overcooked_pz.render import render_rgb

    buffer = io.BytesIO()
    Image.fromarray(render_rgb(frame.layout, frame.state, tile=56)).save(buffer, format="PNG")
    return buffer.getvalue()


def frame_instruction(frame: Any) -> str:
    """The instruction a frame is rated with: its stored ``expected.instruction``, else the oracle's."""
    expected = getattr(frame, "expected", None) or {}
    if isinstance(expected, Mapping) and expected.get("instruction"):
        return str(expected["instruction"])
    from overcooked_pz.adaptation.labels.oracle import label

    return label(frame.situation, with_cbs=False).instruction


def frame_to_item(frame: Any, instruction: str | None = None) -> StudyItem:
    """The one adapter from a scenario frame to a study screen."""
    if not ITEM_ID_RE.match(str(frame.id)):
        raise UserError(f"frame id {frame.id!r}: use letters, digits and _ . : - only (it becomes a URL)")
    text = instruction if instruction is not None else frame_instruction(frame)
    return StudyItem(str(frame.id), png_bytes(frame), text, str(frame.description))


def read_instructions(path: str | Path | None) -> dict[str, str]:
    """``{frame id: instruction}`` from a YAML/JSON mapping, or JSONL rows with ``id`` and ``instruction``."""
    if path is None:
        return {}
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    try:
        if path.suffix == ".jsonl":
            rows = [json.loads(line) for line in text.splitlines() if line.strip()]
            return {str(r["id"]): str(r["instruction"]) for r in rows}
        data = yaml.safe_load(text)
    except (ValueError, KeyError, TypeError, yaml.YAMLError) as exc:
        raise UserError(f"{path}: cannot read instructions: {exc}") from None
    if not isinstance(data, Mapping):
        raise UserError(f"{path}: expected a mapping of frame id to instruction")
    return {str(k): str(v) for k, v in data.items()}


def load_items(frames: str | Path, instructions: Mapping[str, str] | None = None) -> list[StudyItem]:
    """Every frame under ``frames`` as a study item, in file order; ids must be unique."""
    from overcooked_pz.adaptation.frame import load_frames

    instructions = instructions or {}
    items = [frame_to_item(f, instructions.get(str(f.id))) for f in load_frames(frames)]
    seen: set[str] = set()
    for item in items:
        if item.id in seen:
            raise UserError(f"{frames}: two frames have id {item.id!r}")
        seen.add(item.id)
    if not items:
        raise UserError(f"{frames}: no frames")
    return items


# ----------------------------------------------------------------------------- storage
class StudyStore:
    """The ratings database. Thread-safe; one per server."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._db = connect(self.path)
        self._lock = threading.Lock()
        with self._lock:
            self._db.executescript(STUDY_SCHEMA)

    def secret(self) -> bytes:
        """The key participant ids are signed with, made once per database."""
        with self._lock:
            self._db.execute(
                "INSERT OR IGNORE INTO meta (key, value) VALUES ('participant_secret', ?)", (secrets.token_hex(32),)
            )
            row = self._db.execute("SELECT value FROM meta WHERE key='participant_secret'").fetchone()
        return bytes.fromhex(row[0])

    def save_items(self, items: Sequence[StudyItem]) -> None:
        """Keep what each item showed, so the report can name it without the frame files."""
        with self._lock:
            for k, item in enumerate(items):
                self._db.execute(
                    "INSERT INTO items (id, position, instruction, description) VALUES (?,?,?,?)"
                    " ON CONFLICT(id) DO UPDATE SET position=excluded.position, instruction=excluded.instruction,"
                    " description=excluded.description",
                    (item.id, k, item.instruction, item.description),
                )

    def rate(self, participant: str, item: str, reasonability: int, consistency: int) -> None:
        with self._lock:
            self._db.execute(
                "INSERT INTO ratings (participant, item, reasonability, consistency, wall_time) VALUES (?,?,?,?,?)"
                " ON CONFLICT(participant, item) DO UPDATE SET reasonability=excluded.reasonability,"
                " consistency=excluded.consistency, wall_time=excluded.wall_time",
                (participant, item, reasonability, consistency, time.time()),
            )

    def rated(self, participant: str) -> list[str]:
        with self._lock:
            rows = self._db.execute("SELECT item FROM ratings WHERE participant=? ORDER BY wall_time", (participant,))
            return [r[0] for r in rows]

    def close(self) -> None:
        with self._lock:
            self._db.close()


def check_rating(body: Any, known_items: frozenset[str]) -> tuple[str, str, int, int]:
    """``(participant, item, reasonability, consistency)`` from a posted rating, or a UserError."""
    if not isinstance(body, Mapping):
        raise UserError("expected a JSON object")
    participant, item = body.get("participant"), body.get("item")
    if not isinstance(participant, str) or not PARTICIPANT_RE.match(participant):
        raise UserError("participant: expected 1-64 letters, digits, _ or -")
    if not isinstance(item, str) or item not in known_items:
        raise UserError(f"item: unknown item {str(item)[:40]!r}")
    scores = []
    for scale in SCALES:
        value = body.get(scale)
        if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 5:
            raise UserError(f"{scale}: expected an integer 1..5, got {str(value)[:20]!r}")
        scores.append(value)
    return participant, item, scores[0], scores[1]


# ----------------------------------------------------------------------------- report
@dataclass(frozen=True)
class ItemSummary:
    """One row of the paper's table: an item's ratings, mean and sample sd per scale."""

    item: str
    instruction: str
    n: int
    reasonability_mean: float
    reasonability_sd: float
    consistency_mean: float
    consistency_sd: float


def _mean_sd(xs: Sequence[float]) -> tuple[float, float]:
    if not xs:
        return math.nan, math.nan
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd


def summarize_ratings(db_path: str | Path, skipped: list[str] | None = None) -> list[ItemSummary]:
    """Per item (in study order, then any rated item no longer listed), with an ``All`` row last.
    A rating row whose scores are not integers 1..5 is left out and named in ``skipped``."""
    path = Path(db_path)
    if not path.is_file():
        raise UserError(f"{path}: no such database")
    db = connect(path)
    try:
        return _summarize(db, skipped if skipped is not None else [])
    except (sqlite3.DatabaseError, TypeError, IndexError) as exc:
        raise UserError(f"{path}: not a study database ({exc})") from None
    finally:
        db.close()


def _summarize(db: sqlite3.Connection, skipped: list[str]) -> list[ItemSummary]:
    order = {r["id"]: (r["position"], r["instruction"]) for r in db.execute("SELECT * FROM items")}
    by_item: dict[str, list[tuple[int, int]]] = {}
    for r in db.execute("SELECT participant, item, reasonability, consistency FROM ratings"):
        scores = (r["reasonability"], r["consistency"])
        if not all(isinstance(x, int) and 1 <= x <= 5 for x in scores) or not isinstance(r["item"], str):
            skipped.append(
                f"rating of item {str(r['item'])[:40]!r} by {str(r['participant'])[:40]!r}: scores"
                f" {scores[0]!r:.20}, {scores[1]!r:.20} are not integers 1..5"
            )
            continue
        by_item.setdefault(r["item"], []).append(scores)
    rows = []
    for item in sorted(by_item, key=lambda i: (order.get(i, (math.inf, ""))[0], i)):
        rows.append(_row(item, str(order.get(item, (0, ""))[1]), by_item[item]))
    every = [x for xs in by_item.values() for x in xs]
    if every:
        rows.append(_row("All", "", every))
    return rows


def _row(item: str, instruction: str, pairs: Sequence[tuple[int, int]]) -> ItemSummary:
    rm, rsd = _mean_sd([p[0] for p in pairs])
    cm, csd = _mean_sd([p[1] for p in pairs])
    return ItemSummary(item, instruction, len(pairs), rm, rsd, cm, csd)


def ratings_table(rows: Sequence[ItemSummary]) -> str:
    """The paper's table: mean (sd) of each scale per frame."""
    body = [
        (
            r.item,
            r.n,
            f"{r.reasonability_mean:.2f} ({r.reasonability_sd:.2f})",
            f"{r.consistency_mean:.2f} ({r.consistency_sd:.2f})",
            r.instruction,
        )
        for r in rows
    ]
    header = ("Frame", "n", "Reasonability", "Consistency", "Instruction")
    return markdown_table(header, body, (False, True, True, True, False))


def plot_ratings(rows: Sequence[ItemSummary], path: str | Path) -> Path:
    """Grouped bars per frame (both scales), sd as error bars."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    labels = [r.item for r in rows]
    xs = list(range(len(rows)))
    width = 0.38
    fig, ax = plt.subplots(figsize=(max(5.0, 0.9 * len(rows) + 2), 3.8))
    ax.bar(
        [x - width / 2 for x in xs],
        [r.reasonability_mean for r in rows],
        width,
        yerr=[r.reasonability_sd for r in rows],
        capsize=3,
        label="Reasonability",
        color="#2c68e0",
    )
    ax.bar(
        [x + width / 2 for x in xs],
        [r.consistency_mean for r in rows],
        width,
        yerr=[r.consistency_sd for r in rows],
        capsize=3,
        label="Consistency",
        color="#2eaa48",
    )
    ax.set_xticks(xs, labels, rotation=30, ha="right")
    ax.set_ylim(0, 5.5)
    ax.set_ylabel("rating (1-5)")
    ax.set_title("Instruction ratings: mean and sd per frame")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


# ----------------------------------------------------------------------------- server
@dataclass(frozen=True)
class StudyConfig:
    frames: str
    db_path: str
    instructions: str | None = None


def make_study_app(config: StudyConfig, items: Sequence[StudyItem] | None = None, access: Any = None) -> Any:
    """The study application: ``/study`` (the page), its item list, PNGs and ratings, behind the
    same origin and token checks as the play server (:mod:`overcooked_pz.web.guard`)."""
    from overcooked_pz.web.guard import Access, IdIssuer, guard
    from overcooked_pz.web.server import STATIC_DIR

    items = list(items) if items is not None else load_items(config.frames, read_instructions(config.instructions))
    store = StudyStore(config.db_path)
    store.save_items(items)
    state = _StudyState(items, store, IdIssuer(store.secret()))
    app = web.Application(client_max_size=MAX_BODY_BYTES, middlewares=[guard(access or Access())])
    app.router.add_get("/", _to_study)
    app.router.add_get("/study", state.page(STATIC_DIR))
    app.router.add_get("/api/study/items", state.list_items)
    app.router.add_get("/study/frames/{name}", state.image)
    app.router.add_post("/api/study/ratings", state.post_rating)
    app.router.add_static("/static", STATIC_DIR)

    async def close(_app: Any) -> None:
        store.close()

    app.on_cleanup.append(close)
    return app


async def _to_study(request: Any) -> Any:
    raise web.HTTPFound(request.rel_url.with_path("/study"))  # the query (an access token) goes along


class _StudyState:
    """The study server's state (lives on the app)."""

    def __init__(self, items: Sequence[StudyItem], store: StudyStore, ids: Any) -> None:
        self.items = list(items)
        self.by_id = {i.id: i for i in self.items}
        self.known = frozenset(self.by_id)
        self.store = store
        self.ids = ids
        self.posts: dict[str, int] = {}
        """Ratings each participant posted in this server run."""

    def issued(self, participant: Any) -> bool:
        return isinstance(participant, str) and bool(PARTICIPANT_RE.match(participant)) and self.ids.valid(participant)

    def page(self, static: Path) -> Callable[[Any], Any]:
        async def page(request: Any) -> Any:
            if not self.issued(request.query.get("participant")):  # a made-up id is replaced, not adopted
                raise web.HTTPFound(request.rel_url.update_query({"participant": self.ids.issue("p")}))
            return web.FileResponse(static / "study.html", headers={"Cache-Control": "no-store"})

        return page

    async def list_items(self, request: Any) -> Any:
        participant = request.query.get("participant", "")
        done = self.store.rated(participant) if self.issued(participant) else []
        return web.json_response(
            {"items": [i.to_json() for i in self.items], "rated": done, "questions": dict(QUESTIONS)}
        )

    async def image(self, request: Any) -> Any:
        name = request.match_info["name"]
        item = self.by_id.get(name[:-4]) if name.endswith(".png") else None
        if item is None:
            raise web.HTTPNotFound(text="no such frame")
        return web.Response(body=item.image_png, content_type="image/png", headers={"Cache-Control": "max-age=3600"})

    async def post_rating(self, request: Any) -> Any:
        try:
            raw = await asyncio.wait_for(request.read(), BODY_TIMEOUT_S)
            if len(raw) > MAX_BODY_BYTES:
                raise UserError("request too large")
            try:
                body = json.loads(raw)
            except (ValueError, RecursionError):
                raise UserError("body is not valid JSON") from None
            participant, item, reasonability, consistency = check_rating(body, self.known)
        except UserError as exc:
            return web.json_response({"ok": False, "error": str(exc)}, status=400)
        except web.HTTPRequestEntityTooLarge:
            return web.json_response({"ok": False, "error": "request too large"}, status=413)
        except asyncio.TimeoutError:
            return web.json_response({"ok": False, "error": f"body not sent within {BODY_TIMEOUT_S:g} s"}, status=408)
        if not self.issued(participant):
            error = "participant: not an id this server issued (open /study to get one)"
            return web.json_response({"ok": False, "error": error}, status=403)
        limit = POSTS_PER_ITEM * len(self.items)
        if self.posts.get(participant, 0) >= limit:
            error = f"participant: at most {limit} ratings per participant ({POSTS_PER_ITEM} per item)"
            return web.json_response({"ok": False, "error": error}, status=429)
        self.posts[participant] = self.posts.get(participant, 0) + 1
        self.store.rate(participant, item, reasonability, consistency)
        return web.json_response({"ok": True, "rated": self.store.rated(participant)})
