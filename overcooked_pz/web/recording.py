"""Every browser game in SQLite, and its export to the harness's JSONL results format.

Why SQLite: several games write at once from one server process, a crash loses at most the
current tick, and the file can be read while games go on (WAL mode). The export turns each game
into one results record (``overcooked_pz.harness.results``) with its trajectory (which the
results file stores beside itself, as a sweep's), so human-agent games go through the same
``report`` and ``replay`` commands as simulated sweeps.

Tables: ``games`` (one row per game: config, status, totals), ``ticks`` (row 0 is the start
state; row ``k`` is the state after step ``k``, the joint action that led to it, its reward and
the wall time), ``messages`` (both directions of the panel), ``latencies`` (the agent's decision
times, per tick for ``act`` and per module from the policy's own stats at the end).
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import stable_hash
from overcooked_pz.harness.results import ResultsFile
from overcooked_pz.harness.runner import MAX_LATENCY_SAMPLES, RECORD_VERSION, latency_stats

SCHEMA = """
CREATE TABLE IF NOT EXISTS games (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    session TEXT NOT NULL,
    layout TEXT NOT NULL,
    partner TEXT NOT NULL,
    partner_params TEXT NOT NULL,
    agent_index INTEGER NOT NULL,
    human_index INTEGER NOT NULL,
    tick_hz REAL NOT NULL,
    horizon INTEGER NOT NULL,
    seed INTEGER NOT NULL,
    started_at REAL NOT NULL,
    ended_at REAL,
    status TEXT NOT NULL DEFAULT 'running',
    ticks INTEGER NOT NULL DEFAULT 0,
    summary TEXT
);
CREATE TABLE IF NOT EXISTS ticks (
    game_id INTEGER NOT NULL REFERENCES games(id),
    tick INTEGER NOT NULL,
    state TEXT NOT NULL,
    actions TEXT,
    reward REAL NOT NULL DEFAULT 0,
    shaped TEXT,
    wall_time REAL NOT NULL,
    PRIMARY KEY (game_id, tick)
);
CREATE TABLE IF NOT EXISTS messages (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    game_id INTEGER NOT NULL REFERENCES games(id),
    sender INTEGER NOT NULL,
    role TEXT NOT NULL,
    kind TEXT NOT NULL,
    text TEXT NOT NULL,
    intent TEXT NOT NULL,
    tick INTEGER NOT NULL,
    wall_time REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS latencies (
    game_id INTEGER NOT NULL REFERENCES games(id),
    tick INTEGER,
    module TEXT NOT NULL,
    seconds REAL NOT NULL,
    missed INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX IF NOT EXISTS messages_game ON messages(game_id, tick);
CREATE INDEX IF NOT EXISTS latencies_game ON latencies(game_id);
"""

GAME_STATUSES = ("running", "finished", "abandoned", "interrupted", "aborted")
"""``abandoned``: the person left for longer than the grace period; ``interrupted``: the server
stopped mid-game; ``aborted``: the server died mid-game (crash, ``kill -9``), found at the next
start (a game still ``running`` when a server opens the database)."""


def connect(path: str | Path) -> sqlite3.Connection:
    """A connection in WAL mode, safe to share between the event loop and worker threads."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        db = sqlite3.connect(str(path), check_same_thread=False, isolation_level=None, timeout=10)
    except (OSError, sqlite3.Error) as exc:
        raise UserError(f"{path}: cannot open database: {exc}") from None
    try:
        db.execute("PRAGMA journal_mode=WAL")  # the first read of the file: a non-SQLite file fails here
        db.execute("PRAGMA synchronous=NORMAL")
    except sqlite3.DatabaseError as exc:
        db.close()
        raise UserError(f"{path}: not a SQLite database ({exc})") from None
    db.row_factory = sqlite3.Row
    return db


def _json(value: Any) -> str:
    return json.dumps(value, separators=(",", ":"), allow_nan=False, default=str)


@dataclass(frozen=True)
class GameMeta:
    """What a game row says about the game before it starts."""

    session: str
    layout: str
    partner: str
    partner_params: Mapping[str, Any]
    agent_index: int
    human_index: int
    tick_hz: float
    horizon: int
    seed: int


class Recorder:
    """Writes games as they are played. One per server; every method is thread-safe."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._db = connect(self.path)
        self._lock = threading.Lock()
        with self._lock:
            self._db.executescript(SCHEMA)
            self.aborted = self._db.execute(
                "UPDATE games SET status='aborted',"
                " ticks=(SELECT COALESCE(MAX(tick), 0) FROM ticks WHERE game_id=games.id),"
                " ended_at=(SELECT COALESCE(MAX(wall_time), games.started_at) FROM ticks WHERE game_id=games.id)"
                " WHERE status='running'"
            ).rowcount
        """Games a previous server left ``running`` (it crashed), marked ``aborted`` now."""

    def next_game_id(self) -> int:
        """The id the next game will get: its seed, so every recorded game has its own key."""
        with self._lock:
            row = self._db.execute("SELECT COALESCE(MAX(id), 0) + 1 FROM games").fetchone()
        return int(row[0])

    def start_game(self, meta: GameMeta, state: Mapping[str, Any]) -> int:
        """A new game row (and its start state as tick 0); returns the game id."""
        now = time.time()
        with self._lock:
            cur = self._db.execute(
                "INSERT INTO games (session, layout, partner, partner_params, agent_index, human_index, tick_hz,"
                " horizon, seed, started_at) VALUES (?,?,?,?,?,?,?,?,?,?)",
                (
                    meta.session,
                    meta.layout,
                    meta.partner,
                    _json(dict(meta.partner_params)),
                    meta.agent_index,
                    meta.human_index,
                    meta.tick_hz,
                    meta.horizon,
                    meta.seed,
                    now,
                ),
            )
            game_id = int(cur.lastrowid or 0)
            self._db.execute(
                "INSERT INTO ticks (game_id, tick, state, wall_time) VALUES (?,?,?,?)", (game_id, 0, _json(state), now)
            )
        return game_id

    def record_tick(
        self,
        game_id: int,
        tick: int,
        state: Mapping[str, Any],
        actions: Sequence[int],
        reward: float,
        shaped: Sequence[float],
    ) -> None:
        """The state after step ``tick`` and the joint action that produced it."""
        with self._lock:
            self._db.execute(
                "INSERT INTO ticks (game_id, tick, state, actions, reward, shaped, wall_time) VALUES (?,?,?,?,?,?,?)",
                (game_id, tick, _json(state), _json(list(actions)), reward, _json(list(shaped)), time.time()),
            )

    def record_message(
        self, game_id: int, sender: int, role: str, kind: str, text: str, intent: Mapping[str, Any], tick: int
    ) -> None:
        with self._lock:
            self._db.execute(
                "INSERT INTO messages (game_id, sender, role, kind, text, intent, tick, wall_time) VALUES (?,?,?,?,?,?,?,?)",
                (game_id, sender, role, kind, text, _json(dict(intent)), tick, time.time()),
            )

    def record_latency(self, game_id: int, tick: int | None, module: str, seconds: float, missed: bool = False) -> None:
        with self._lock:
            self._db.execute(
                "INSERT INTO latencies (game_id, tick, module, seconds, missed) VALUES (?,?,?,?,?)",
                (game_id, tick, module, seconds, int(missed)),
            )

    def finish_game(self, game_id: int, status: str, ticks: int, summary: Mapping[str, Any]) -> None:
        """Close the game row with its status (see :data:`GAME_STATUSES`) and totals."""
        if status not in GAME_STATUSES:
            raise ValueError(f"unknown game status {status!r}")
        with self._lock:
            self._db.execute(
                "UPDATE games SET ended_at=?, status=?, ticks=?, summary=? WHERE id=?",
                (time.time(), status, ticks, _json(dict(summary)), game_id),
            )

    def close(self) -> None:
        with self._lock:
            self._db.close()


# ----------------------------------------------------------------------------- export
def open_existing(path: str | Path) -> sqlite3.Connection:
    """A database that must already hold games (export and tests read with this)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such database")
    db = connect(path)
    try:
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as exc:
        db.close()
        raise UserError(f"{path}: not a SQLite database ({exc})") from None
    if "games" not in tables:
        db.close()
        raise UserError(f"{path}: not a games database (no 'games' table)")
    return db


def _loads(raw: str | None, default: Any) -> Any:
    return default if raw is None else json.loads(raw)


def game_record(db: sqlite3.Connection, game_id: int) -> dict[str, Any]:
    """One game as a harness results record, with its trajectory."""
    game = db.execute("SELECT * FROM games WHERE id=?", (game_id,)).fetchone()
    if game is None:
        raise UserError(f"no game {game_id} in this database")
    summary = _loads(game["summary"], {})
    agent, human = int(game["agent_index"]), int(game["human_index"])
    partners: list[dict[str, Any]] = [{}, {}]
    partners[agent] = {"name": game["partner"], "params": _loads(game["partner_params"], {})}
    partners[human] = {"name": "human", "params": {"session": game["session"]}}
    clock = f"wallclock@{float(game['tick_hz']):g}Hz/measured"
    rows = db.execute("SELECT tick, state, actions FROM ticks WHERE game_id=? ORDER BY tick", (game_id,)).fetchall()
    states = [json.loads(r["state"]) for r in rows]
    actions = [json.loads(r["actions"]) for r in rows if r["actions"] is not None]
    messages = [
        {
            "tick": m["tick"],
            "sender": m["sender"],
            "role": m["role"],
            "kind": m["kind"],
            "text": m["text"],
            "intent": json.loads(m["intent"]),
            "wall_time": m["wall_time"],
        }
        for m in db.execute("SELECT * FROM messages WHERE game_id=? ORDER BY id", (game_id,))
    ]
    latency, samples, missed = _latencies(db, game_id, agent)
    counters: list[dict[str, int]] = [{}, {}]
    counters[agent] = dict(summary.get("agent_counters", {}))
    counters[agent]["late_answers"] = missed
    counters[agent]["missed_ticks"] = int(summary.get("missed_ticks", 0))
    team = f"{game['partner']}+human" if agent == 0 else f"human+{game['partner']}"
    config = {"source": "web", "layout": game["layout"], "partners": partners, "tick_hz": game["tick_hz"]}
    config["horizon"] = game["horizon"]
    return {
        "config_hash": stable_hash(config),
        "team": team,
        "partners": partners,
        "layout": game["layout"],
        "fluency": None,
        "seed": int(game["seed"]),
        "clock": clock,
        "horizon": int(game["horizon"]),
        "score": float(summary.get("score", 0.0)),
        "score_by_agent": summary.get("score_by_agent", [0.0, 0.0]),
        "shaped_by_agent": summary.get("shaped_by_agent", [0.0, 0.0]),
        "deliveries": int(summary.get("deliveries", 0)),
        "collisions": int(summary.get("collisions", 0)),
        "stuck_steps": int(summary.get("stuck_steps", 0)),
        "messages": len(messages),
        "adaptations": int(counters[agent].get("adaptations", 0)),
        "instructions": sum(1 for m in messages if m["role"] == "agent" and m["kind"] == "instruction"),
        "latency": latency,
        "latency_samples": samples,
        "counters": counters,
        "failures": int(summary.get("failures", 0)),
        "wall_time": round(float((game["ended_at"] or game["started_at"]) - game["started_at"]), 4),
        "version": _version(),
        "record_version": RECORD_VERSION,
        "source": "web",
        "game_id": int(game["id"]),
        "session": game["session"],
        "status": game["status"],
        "ticks": len(actions),
        "trajectory": {
            "layout": game["layout"],
            "horizon": int(game["horizon"]),
            "states": states,
            "actions": actions,
            "messages": messages,
        },
    }


def _latencies(db: sqlite3.Connection, game_id: int, agent: int) -> tuple[dict[str, Any], dict[str, list[float]], int]:
    by_module: dict[str, list[float]] = {}
    missed = 0
    for row in db.execute("SELECT module, seconds, missed FROM latencies WHERE game_id=? ORDER BY rowid", (game_id,)):
        by_module.setdefault(f"p{agent}.{row['module']}", []).append(float(row["seconds"]))
        missed += int(row["missed"])
    stats = {k: latency_stats(v) for k, v in sorted(by_module.items())}
    samples = {k: [round(x, 6) for x in v[:MAX_LATENCY_SAMPLES]] for k, v in sorted(by_module.items())}
    return stats, samples, missed


def _version() -> str:
    from overcooked_pz import __version__

    return str(__version__)


def game_ids(db: sqlite3.Connection, statuses: Sequence[str] = ("finished",)) -> list[int]:
    marks = ",".join("?" * len(statuses))
    return [
        int(r[0]) for r in db.execute(f"SELECT id FROM games WHERE status IN ({marks}) ORDER BY id", tuple(statuses))
    ]


def iter_records(
    path: str | Path, statuses: Sequence[str] = ("finished",), skipped: list[str] | None = None
) -> Iterator[dict[str, Any]]:
    """Results records of the games with one of ``statuses``, in game order. A game whose rows
    cannot be read (bad JSON, a wrong type) is left out and named in ``skipped``; the others go on."""
    unknown = sorted(set(statuses) - set(GAME_STATUSES))
    if unknown:
        raise UserError(f"unknown game status {unknown[0]!r} (known: {', '.join(GAME_STATUSES)})")
    db = open_existing(path)
    try:
        try:
            ids = game_ids(db, statuses)
        except sqlite3.DatabaseError as exc:
            raise UserError(f"{path}: not a games database ({exc})") from None
        for game_id in ids:
            try:
                record = game_record(db, game_id)
            except (ValueError, TypeError, KeyError, IndexError, sqlite3.DatabaseError) as exc:
                if skipped is None:
                    raise UserError(f"{path}: game {game_id}: unreadable ({type(exc).__name__}: {exc})") from None
                skipped.append(f"game {game_id} of {path}: unreadable ({type(exc).__name__}: {str(exc)[:120]})")
                continue
            yield record
    finally:
        db.close()


def count_games(db_path: str | Path) -> dict[str, int]:
    """How many games the database holds per status."""
    db = open_existing(db_path)
    try:
        return {str(r[0]): int(r[1]) for r in db.execute("SELECT status, COUNT(*) FROM games GROUP BY status")}
    except sqlite3.DatabaseError as exc:
        raise UserError(f"{db_path}: not a games database ({exc})") from None
    finally:
        db.close()


def export_jsonl(
    db_path: str | Path, out: str | Path, statuses: Sequence[str] = ("finished",), skipped: list[str] | None = None
) -> int:
    """Write the games as a fresh results file (one record per game); returns how many. Unreadable
    games are named in ``skipped`` (when given) and the rest exported."""
    open_existing(db_path).close()  # a missing or non-SQLite file is refused before ``out`` is touched
    out = Path(out)
    if out.exists():
        out.unlink()
    results = ResultsFile(out)
    results.prepare()
    n = 0
    for record in iter_records(db_path, statuses, skipped):
        results.append(record)
        n += 1
    return n
