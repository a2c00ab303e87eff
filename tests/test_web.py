"""The play server and the study server, through aiohttp's test client (real sockets on 127.0.0.1)."""

from __future__ import annotations

import asyncio
import json
import sqlite3
import time
from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("aiohttp")

from aiohttp import WSMsgType  # noqa: E402
from aiohttp.test_utils import TestClient, TestServer  # noqa: E402
from yarl import URL  # noqa: E402

from baselines import StayAgent  # noqa: E402
from overcooked_pz.cli import main  # noqa: E402
from overcooked_pz.constants import ACTION_STAY  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.harness.keys import record_key  # noqa: E402
from overcooked_pz.harness.replay import load_trajectory  # noqa: E402
from overcooked_pz.harness.results import load_records  # noqa: E402
from overcooked_pz.layout import load_layout  # noqa: E402
from overcooked_pz.policy import Message, Policy  # noqa: E402
from overcooked_pz.state import OvercookedState  # noqa: E402
from overcooked_pz.web.games import MAX_CHAT_CHARS, Game, GameConfig  # noqa: E402
from overcooked_pz.web.recording import export_jsonl  # noqa: E402
from overcooked_pz.web.server import HUB_KEY, MAX_FRAME_BYTES, ServerConfig, make_app  # noqa: E402

HUMAN = 1  # the person is green, player 1; the agent is blue, player 0


class TalkingAgent(Policy):
    """Walks east/west and sends an instruction on its third tick; keeps what it was told."""

    name = "talking"

    def __init__(self) -> None:
        super().__init__()
        self.heard: list[Message] = []

    def receive(self, message: Message) -> None:
        self.heard.append(message)

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        if state.timestep == 2:
            self.send("Please bring a dish.", "instruction", state.timestep, action="pickup", item="dish")
            self.send("I will adapt to location [2, 1].", "notice", state.timestep, action="adapt_to", cell=[2, 1])
        return 2 if state.timestep % 4 < 2 else 3


class SlowAgent(Policy):
    """Thinks far longer than a tick: the game must go on without it."""

    name = "slow"

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        time.sleep(0.3)
        return 2


def run(coro: Any) -> Any:
    return asyncio.run(asyncio.wait_for(coro, 30))


@asynccontextmanager
async def serve(tmp_path: Path, factory: Callable[[], Policy] = StayAgent, **game: Any) -> AsyncIterator[TestClient]:
    settings = {"layout": "cramped_room", "partner": "test", "tick_hz": 30.0, "horizon": 1000, **game}
    grace = settings.pop("grace", 30.0)
    config = ServerConfig(GameConfig(**settings), db_path=str(tmp_path / "games.sqlite"), grace_s=grace)
    async with TestClient(TestServer(make_app(config, factory))) as client:
        yield client


async def frame(ws: Any, kind: str, timeout: float = 5.0) -> dict[str, Any]:
    """The next frame of a type, skipping others."""
    deadline = time.monotonic() + timeout
    while True:
        msg = await ws.receive(timeout=max(0.01, deadline - time.monotonic()))
        if msg.type != WSMsgType.TEXT:
            raise AssertionError(f"socket ended: {msg.type} {msg.data!r}")
        data = json.loads(msg.data)
        if data["type"] == kind:
            return data


def issued(client: TestClient, label: str) -> str:
    """The session id the server would issue for ``label`` (ids are signed by the server)."""
    return client.server.app[HUB_KEY].ids.sign(label)


async def join(client: TestClient, session: str, **extra: Any) -> tuple[Any, dict[str, Any]]:
    ws = await client.ws_connect(f"/ws?session={issued(client, session)}")
    await ws.send_json({"type": "join", **extra})
    return ws, await frame(ws, "hello")


async def move_until(ws: Any, action: str, ticks: int = 10) -> dict[str, Any]:
    """Press a key every tick until a tick frame shows the person took it."""
    for _ in range(ticks * 3):
        await ws.send_json({"type": "action", "action": action})
        tick = await frame(ws, "tick")
        if tick["actions"] and tick["actions"][HUMAN] == ["north", "south", "east", "west"].index(action):
            return tick
    raise AssertionError(f"action {action} never taken")


def human_pos(data: dict[str, Any]) -> list[int]:
    return data["state"]["players"][HUMAN]["position"]


# ----------------------------------------------------------------------------- play


def test_page_redirects_to_a_session_and_serves_the_game(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            r = await client.get("/", allow_redirects=False)
            assert r.status == 302
            assert "session=" in r.headers["Location"]
            r = await client.get(r.headers["Location"])
            assert r.status == 200
            assert "kitchen" in await r.text()
            assert "opz_session" in r.cookies
            r = await client.get("/static/game.js")
            assert r.status == 200
            layouts = await (await client.get("/api/layouts")).json()
            assert "cramped_room" in layouts["layouts"]

    run(go())


def test_actions_move_the_player(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            ws, hello = await join(client, "session-move")
            assert hello["layout"]["name"] == "cramped_room"
            assert hello["human_index"] == HUMAN
            assert human_pos(hello) == [3, 1]
            tick = await move_until(ws, "west")
            assert human_pos(tick) == [2, 1]
            tick = await move_until(ws, "south")
            assert human_pos(tick) == [2, 2]
            # no key: the person stays
            later = await frame(ws, "tick")
            later = await frame(ws, "tick")
            assert later["actions"][HUMAN] == ACTION_STAY
            assert human_pos(later) == [2, 2]

    run(go())


def test_garbage_gets_error_frames_and_the_server_survives(tmp_path: Path) -> None:
    garbage = [
        "not json",
        "[1, 2, 3]",
        '"a string"',
        "{}",
        '{"type": "fly"}',
        '{"type": "action", "action": "teleport"}',
        '{"type": "action", "action": {"nested": true}}',
        '{"type": "action", "action": 5}',
        json.dumps({"type": "chat", "text": "x" * (MAX_CHAT_CHARS + 1)}),
        '{"type": "chat", "text": ""}',
        '{"type": "chat", "text": 12}',
        '{"type": "restart"}',
        '{"type": "join", "layout": "../../etc/passwd"}',
    ]

    async def go() -> None:
        async with serve(tmp_path) as client:
            fresh = await client.ws_connect(f"/ws?session={issued(client, 'not-joined-yet')}")
            await fresh.send_json({"type": "action", "action": "north"})
            assert "join" in (await frame(fresh, "error"))["error"]
            await fresh.send_bytes(b"\x00\x01binary")
            assert "binary" in (await frame(fresh, "error"))["error"]
            ws, _ = await join(client, "session-garbage")
            for text in garbage:
                await ws.send_str(text)
                error = await frame(ws, "error")
                assert error["error"], text
                assert "Traceback" not in error["error"], text
            await ws.send_json({"type": "ping"})
            assert (await frame(ws, "pong"))["type"] == "pong"
            await move_until(ws, "west")
            bad = await client.ws_connect("/ws?session=../x")
            assert "session" in (await frame(bad, "error"))["error"]

    run(go())


def test_oversize_frames_are_rejected(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            ws, first = await join(client, "session-big")
            await ws.send_str(json.dumps({"type": "chat", "text": "y" * MAX_FRAME_BYTES}))
            assert "too large" in (await frame(ws, "error"))["error"]
            await ws.send_json({"type": "ping"})
            await frame(ws, "pong")
            await ws.send_str("z" * 200_000)  # past the hard limit: the server hangs up
            msg = await ws.receive(timeout=5)
            while msg.type == WSMsgType.TEXT:
                msg = await ws.receive(timeout=5)
            assert msg.type in (WSMsgType.CLOSE, WSMsgType.CLOSED, WSMsgType.CLOSING, WSMsgType.ERROR)
            ws2, hello = await join(client, "session-big")
            assert hello["game_id"] == first["game_id"]  # the hang-up kept the game for the grace period
            await move_until(ws2, "west")

    run(go())


def test_unknown_layout_is_rejected_and_known_one_used(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-layout')}")
            await ws.send_json({"type": "join", "layout": "no_such_kitchen"})
            assert "unknown layout" in (await frame(ws, "error"))["error"]
            await ws.send_json({"type": "join", "layout": "/etc/passwd"})
            assert "unknown layout" in (await frame(ws, "error"))["error"]
            await ws.send_json({"type": "join", "layout": "coordination_ring"})
            hello = await frame(ws, "hello")
            assert hello["layout"]["name"] == "coordination_ring"

    run(go())
    with pytest.raises(UserError, match="unknown layout"):
        make_app(ServerConfig(GameConfig(layout="../nowhere")), StayAgent)


def test_reconnect_resumes_the_same_game(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            ws, hello = await join(client, "session-again")
            await move_until(ws, "west")
            await ws.close()
            await asyncio.sleep(0.3)  # the game goes on meanwhile
            ws2, again = await join(client, "session-again")
            assert again["game_id"] == hello["game_id"]
            assert again["resumed"]
            assert again["tick"] > 5
            assert human_pos(again) == [2, 1]
            tick = await move_until(ws2, "south")
            assert human_pos(tick) == [2, 2]

    run(go())


def test_a_game_is_abandoned_after_the_grace_period(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path, grace=0.2) as client:
            ws, hello = await join(client, "session-leave")
            await ws.close()
            await asyncio.sleep(1.0)
            ws2, again = await join(client, "session-leave")
            assert again["game_id"] != hello["game_id"]
            assert not again["resumed"]

    run(go())
    db = sqlite3.connect(tmp_path / "games.sqlite")
    assert [r[0] for r in db.execute("SELECT status FROM games ORDER BY id")][0] == "abandoned"


def test_two_sessions_are_independent(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path) as client:
            a, hello_a = await join(client, "session-aaaa")
            b, hello_b = await join(client, "session-bbbb")
            assert hello_a["game_id"] != hello_b["game_id"]
            await move_until(a, "west")
            tick_b = await frame(b, "tick")
            assert human_pos(tick_b) == [3, 1]
            await a.send_json({"type": "chat", "text": "only for a"})
            assert (await frame(a, "message"))["message"]["text"] == "only for a"
            for _ in range(3):
                tick_b = await frame(b, "tick")
            assert human_pos(tick_b) == [3, 1]

    run(go())


def test_agent_messages_reach_the_panel_and_chat_reaches_the_agent(tmp_path: Path) -> None:
    agents: list[TalkingAgent] = []

    def factory() -> TalkingAgent:
        agents.append(TalkingAgent())
        return agents[-1]

    async def go() -> None:
        async with serve(tmp_path, factory) as client:
            ws, hello = await join(client, "session-talk")
            first = await frame(ws, "message")
            second = await frame(ws, "message")
            assert first["message"]["role"] == "agent"
            assert first["message"]["kind"] == "instruction"
            assert first["message"]["text"] == "Please bring a dish."
            assert first["message"]["tick"] >= 2
            assert second["message"]["kind"] == "notice"
            assert second["message"]["intent"]["action"] == "adapt_to"
            for text in ("OK", "No", "on my way"):
                await ws.send_json({"type": "chat", "text": text})
                echo = await frame(ws, "message")
                assert echo["message"]["role"] == "human"
                assert echo["message"]["text"] == text
            for _ in range(5):
                await frame(ws, "tick")
            ws2, again = await join(client, "session-talk")
            assert [m["text"] for m in again["messages"]][:2] == [
                "Please bring a dish.",
                "I will adapt to location [2, 1].",
            ]

    run(go())
    heard = agents[-1].heard
    assert [m.text for m in heard] == ["OK", "No", "on my way"]
    assert all(m.kind == "chat" for m in heard)
    assert [m.intent for m in heard] == [{"reply": "ok"}, {"reply": "no"}, {}]


def test_a_slow_agent_never_stalls_the_tick(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path, SlowAgent, tick_hz=20.0) as client:
            ws, _ = await join(client, "session-slow")
            ticks = [await frame(ws, "tick") for _ in range(20)]
            # every act takes 0.3 s, six ticks at 20 Hz: a tick that waited for it would miss nothing
            missed = [t["agent_missed"] for t in ticks]
            assert sum(missed) >= 12
            assert not all(missed)
            moved = [t for t in ticks if t["actions"][0] == 2]
            assert moved, "the slow agent's answers still land now and then"

    run(go())


def test_games_are_recorded_and_export_to_results(tmp_path: Path) -> None:
    async def go() -> None:
        async with serve(tmp_path, TalkingAgent, horizon=24, tick_hz=40.0) as client:
            ws, hello = await join(client, "session-record")
            await ws.send_json({"type": "chat", "text": "hello robot"})
            await move_until(ws, "west")
            over = await frame(ws, "over")
            assert over["score"] == 0
            await ws.send_json({"type": "restart"})
            again = await frame(ws, "hello")
            assert again["game_id"] != hello["game_id"]
            assert again["tick"] == 0

    run(go())
    db_path = tmp_path / "games.sqlite"
    db = sqlite3.connect(db_path)
    games = db.execute("SELECT id, status, ticks, layout, partner FROM games ORDER BY id").fetchall()
    assert games[0][1:] == ("finished", 24, "cramped_room", "test")
    first = games[0][0]
    ticks = db.execute("SELECT tick, state, actions FROM ticks WHERE game_id=? ORDER BY tick", (first,)).fetchall()
    assert [t[0] for t in ticks] == list(range(25))
    assert ticks[0][2] is None
    assert json.loads(ticks[1][1])["timestep"] == 1
    assert len(json.loads(ticks[1][2])) == 2
    roles = db.execute("SELECT role, kind, text, tick FROM messages WHERE game_id=? ORDER BY id", (first,)).fetchall()
    assert ("human", "chat", "hello robot") in [r[:3] for r in roles]
    assert ("agent", "instruction", "Please bring a dish.") in [r[:3] for r in roles]
    assert db.execute("SELECT COUNT(*) FROM latencies WHERE game_id=? AND module='act'", (first,)).fetchone()[0] >= 20

    out = tmp_path / "games.jsonl"
    assert main(["play", "export", str(db_path), "--out", str(out)]) == 0
    records = load_records(out)
    assert len(records) == 1  # the restarted game is still running (interrupted) when the server stopped
    rec = records[0]
    for key in (
        "config_hash",
        "team",
        "partners",
        "layout",
        "seed",
        "clock",
        "score",
        "deliveries",
        "collisions",
        "instructions",
        "latency",
    ):
        assert key in rec, key
    assert rec["team"] == "test+human"
    assert rec["partners"][1]["name"] == "human"
    assert rec["instructions"] == 1
    assert rec["latency"]["p0.act"]["n"] >= 20
    record_key(rec)
    trajectory = load_trajectory(out, 0)
    assert len(trajectory["states"]) == 25
    assert len(trajectory["actions"]) == 24
    assert trajectory["states"][0] == json.loads(ticks[0][1])
    assert any(m["text"] == "hello robot" for m in trajectory["messages"])
    assert export_jsonl(db_path, out, ("finished", "interrupted")) == 2
    assert main(["replay", str(out), "--episode", "0", "--out", str(tmp_path / "strip.png")]) == 0


def test_game_rules_without_a_server() -> None:
    layout = load_layout("cramped_room")
    game = Game(GameConfig(partner="stay", horizon=3), layout, StayAgent(), "session-unit")
    game.set_action("west")
    game.set_action("south")  # the latest press in a tick wins
    deadline = time.monotonic() + 2
    while game._future is not None and not game._future.done() and time.monotonic() < deadline:
        time.sleep(0.005)
    result = game.advance()
    assert result.actions == (ACTION_STAY, 1)
    assert game.state.players[HUMAN].position == (3, 2)
    with pytest.raises(UserError, match="unknown action .jump."):
        game.set_action("jump")
    with pytest.raises(UserError, match="empty message"):
        game.add_chat("\x00\x01")
    for k in range(10):
        game.add_chat(f"message {k}")
    with pytest.raises(UserError, match="too many"):
        game.add_chat("one more")
    game.advance()
    assert game.advance().over
    assert game.status == "finished"


# ----------------------------------------------------------------------------- study


def make_frames(folder: Path) -> list[str]:
    """Two frames from the start of two kitchens, with instructions stored as the label."""
    from overcooked_pz.adaptation.frame import Situation, make_frame, save_frame
    from overcooked_pz.rules import initial_state

    ids = []
    for k, name in enumerate(("cramped_room", "coordination_ring")):
        layout = load_layout(name)
        situation = Situation.from_game(layout, initial_state(layout))
        frame = make_frame(
            f"frame-{k}", layout, situation.state, situation.goals, expected={"instruction": f"Instruction {k}"}
        )
        save_frame(frame, folder / f"frame-{k}.yaml")
        ids.append(frame.id)
    return ids


def test_study_ratings_are_stored_and_reported(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from overcooked_pz.web.study import StudyConfig, make_study_app, summarize_ratings

    frames = tmp_path / "frames"
    ids = make_frames(frames)
    db_path = tmp_path / "study.sqlite"

    async def go() -> None:
        app = make_study_app(StudyConfig(str(frames), str(db_path)))
        async with TestClient(TestServer(app)) as client:
            r = await client.get("/study", allow_redirects=False)
            assert r.status == 302
            p1 = str(URL(r.headers["Location"]).query["participant"])
            p2 = str(URL((await client.get("/study", allow_redirects=False)).headers["Location"]).query["participant"])
            assert p1 != p2
            assert (await client.get(f"/study?participant={p1}")).status == 200
            data = await (await client.get(f"/api/study/items?participant={p1}")).json()
            assert [i["id"] for i in data["items"]] == ids
            assert data["rated"] == []
            assert data["items"][0]["instruction"] == "Instruction 0"
            png = await client.get(data["items"][0]["image"])
            assert png.status == 200
            assert (await png.read())[:4] == b"\x89PNG"
            assert (await client.get("/study/frames/../../etc/passwd.png")).status == 404
            assert (await client.get("/study/frames/nope.png")).status == 404
            ratings = [(p1, ids[0], 5, 4), (p2, ids[0], 3, 4), (p1, ids[1], 2, 1), (p2, ids[1], 4, 5)]
            for participant, item, reas, cons in [(p1, ids[0], 1, 1), *ratings]:
                body = {"participant": participant, "item": item, "reasonability": reas, "consistency": cons}
                r = await client.post("/api/study/ratings", json=body)
                assert r.status == 200
                assert (await r.json())["ok"]
            for bad in (
                {"participant": p1, "item": ids[0], "reasonability": 6, "consistency": 1},
                {"participant": p1, "item": ids[0], "reasonability": True, "consistency": 1},
                {"participant": p1, "item": "other", "reasonability": 3, "consistency": 1},
                {"participant": "../p", "item": ids[0], "reasonability": 3, "consistency": 1},
                [1, 2],
            ):
                r = await client.post("/api/study/ratings", json=bad)
                assert r.status == 400
                assert not (await r.json())["ok"]
            json_type = {"Content-Type": "application/json"}
            r = await client.post("/api/study/ratings", data=b"{not json", headers=json_type)
            assert r.status == 400
            r = await client.post("/api/study/ratings", data=b"[" * 3000, headers=json_type)
            assert r.status == 400
            r = await client.post("/api/study/ratings", data=b"x" * 10_000, headers=json_type)
            assert r.status in (400, 413)
            data = await (await client.get(f"/api/study/items?participant={p1}")).json()
            assert sorted(data["rated"]) == sorted(ids)

    run(go())
    rows = summarize_ratings(db_path)
    assert [r.item for r in rows] == [*ids, "All"]
    assert rows[0].n == 2
    assert rows[0].reasonability_mean == 4.0
    assert rows[0].consistency_mean == 4.0
    assert rows[0].reasonability_sd == pytest.approx(2**0.5)
    assert rows[1].reasonability_mean == 3.0
    assert rows[-1].n == 4
    out = tmp_path / "report"
    assert main(["study", "report", "--db", str(db_path), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "| frame-0 | 2 | 4.00 (1.41) | 4.00 (0.00) | Instruction 0 |" in printed
    assert (out / "ratings.png").read_bytes()[:4] == b"\x89PNG"
