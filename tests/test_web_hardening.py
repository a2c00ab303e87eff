"""The play and study servers against a hostile network (issue 26): DNS rebinding (a foreign Host
with a matching Origin), made-up session and participant ids, a rating flood, slowloris, a
flood of log lines, the token in the access log; ``play`` says it stopped; ``play export`` and
``study report`` on a file that is not SQLite or with one bad row."""

from __future__ import annotations

import asyncio
import json
import logging
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("aiohttp")

from aiohttp import ClientSession, WSMsgType, WSServerHandshakeError  # noqa: E402
from aiohttp.test_utils import TestClient, TestServer  # noqa: E402
from yarl import URL  # noqa: E402

from baselines import StayAgent  # noqa: E402
from overcooked_pz.cli import main  # noqa: E402
from overcooked_pz.layout import load_layout  # noqa: E402
from overcooked_pz.rules import initial_state  # noqa: E402
from overcooked_pz.web.games import GameConfig  # noqa: E402
from overcooked_pz.web.guard import Access  # noqa: E402
from overcooked_pz.web.recording import GameMeta, Recorder  # noqa: E402
from overcooked_pz.web.server import HUB_KEY, ServerConfig, make_app  # noqa: E402
from overcooked_pz.web.serving import RateLimitedFilter, ServeLimits, start  # noqa: E402
from overcooked_pz.web.study import POSTS_PER_ITEM, StudyConfig, StudyItem, StudyStore, make_study_app  # noqa: E402

EVIL = "evil.example"


def run(coro: Any) -> Any:
    return asyncio.run(asyncio.wait_for(coro, 30))


def play_app(tmp_path: Path, **config: Any) -> Any:
    game = GameConfig(layout="cramped_room", partner="test", tick_hz=30.0, horizon=30)
    return make_app(ServerConfig(game, db_path=str(tmp_path / "games.sqlite"), **config), StayAgent)


def study_app(tmp_path: Path, n_items: int = 2) -> Any:
    items = [StudyItem(f"frame-{k}", b"\x89PNG", f"Instruction {k}", "a kitchen") for k in range(n_items)]
    return make_study_app(StudyConfig("unused", str(tmp_path / "study.sqlite")), items)


async def issued_participant(client: TestClient) -> str:
    r = await client.get("/study", allow_redirects=False)
    return str(URL(r.headers["Location"]).query["participant"])


def rating(participant: str, item: str = "frame-0") -> dict[str, Any]:
    return {"participant": participant, "item": item, "reasonability": 4, "consistency": 5}


# ----------------------------------------------------------------------------- Host: DNS rebinding


def test_a_rebound_host_is_refused_even_with_a_matching_origin(tmp_path: Path) -> None:
    rebound = {"Host": EVIL, "Origin": f"http://{EVIL}"}  # what a rebinding page sends: same-origin to itself

    async def go() -> None:
        async with TestClient(TestServer(play_app(tmp_path))) as client:
            api = await client.get("/api/layouts", headers=rebound)
            assert api.status == 403
            assert "Host 'evil.example' refused" in (await api.json())["error"]
            sid = client.server.app[HUB_KEY].ids.issue()
            with pytest.raises(WSServerHandshakeError, match="403"):
                await client.ws_connect(f"/ws?session={sid}", headers=rebound)
            own = await client.get("/api/layouts", headers={"Origin": f"http://{client.host}:{client.port}"})
            assert own.status == 200

    run(go())


def test_a_rebound_host_cannot_post_ratings(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(study_app(tmp_path))) as client:
            me = await issued_participant(client)
            r = await client.post("/api/study/ratings", json=rating(me), headers={"Host": f"{EVIL}:8001"})
            assert r.status == 403
        rows = sqlite3.connect(tmp_path / "study.sqlite").execute("SELECT COUNT(*) FROM ratings").fetchone()[0]
        assert rows == 0

    run(go())


@pytest.mark.parametrize(
    ("bind", "allow", "host", "allowed"),
    [
        ("127.0.0.1", (), "127.0.0.1:8000", True),
        ("127.0.0.1", (), "localhost:8000", True),
        ("127.0.0.1", (), "[::1]:8000", True),
        ("127.0.0.1", (), "evil.example:8000", False),
        ("127.0.0.1", (), "192.168.1.20:8000", False),
        ("127.0.0.1", ("lab.example",), "lab.example", True),
        ("127.0.0.1", ("*",), "anything.example", True),
        ("192.168.1.20", (), "192.168.1.20:8000", True),
        ("192.168.1.20", (), "evil.example", False),
        ("0.0.0.0", (), "10.1.2.3:8000", True),  # a wildcard bind answers on every address it has
        ("0.0.0.0", (), "evil.example:8000", False),
    ],
)
def test_host_names_a_server_answers_to(bind: str, allow: tuple[str, ...], host: str, allowed: bool) -> None:
    assert Access.for_host(bind, allow_hosts=allow).host_allowed(host) is allowed


# ----------------------------------------------------------------------------- ids issued by the server


def test_a_client_chosen_session_id_is_replaced_not_adopted(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(play_app(tmp_path))) as client:
            r = await client.get("/?session=mychosen-session-id", allow_redirects=False)
            assert r.status == 302
            given = URL(r.headers["Location"]).query["session"]
            assert given != "mychosen-session-id"
            assert client.server.app[HUB_KEY].ids.valid(given)
            ws = await client.ws_connect("/ws?session=mychosen-session-id")
            msg = await ws.receive(timeout=5)
            assert msg.type == WSMsgType.TEXT
            assert "unknown session id" in json.loads(msg.data)["error"]
            assert client.server.app[HUB_KEY].sessions == {}

    run(go())


def test_an_edited_session_id_is_refused(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(play_app(tmp_path))) as client:
            good = client.server.app[HUB_KEY].ids.issue()
            edited = good[:-1] + ("0" if good[-1] != "0" else "1")
            ws = await client.ws_connect(f"/ws?session={edited}")
            assert "unknown session id" in json.loads((await ws.receive(timeout=5)).data)["error"]

    run(go())


def test_ratings_from_made_up_participants_are_refused(tmp_path: Path) -> None:
    """The issue's flood: 500 ratings from 500 invented ids; none is stored."""

    async def go() -> None:
        async with TestClient(TestServer(study_app(tmp_path))) as client:
            statuses = set()
            for k in range(500):
                r = await client.post("/api/study/ratings", json=rating(f"p{k:04d}"))
                statuses.add(r.status)
            assert statuses == {403}
            r = await client.post("/api/study/ratings", json=rating("p0001"))
            assert "not an id this server issued" in (await r.json())["error"]

    run(go())
    assert sqlite3.connect(tmp_path / "study.sqlite").execute("SELECT COUNT(*) FROM ratings").fetchone()[0] == 0


def test_ratings_per_participant_are_capped(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(study_app(tmp_path, n_items=2))) as client:
            me = await issued_participant(client)
            limit = POSTS_PER_ITEM * 2
            for k in range(limit):
                r = await client.post("/api/study/ratings", json=rating(me, f"frame-{k % 2}"))
                assert r.status == 200
            over = await client.post("/api/study/ratings", json=rating(me))
            assert over.status == 429
            assert f"at most {limit} ratings per participant" in (await over.json())["error"]

    run(go())


def test_participant_ids_survive_a_restart_of_the_study_server(tmp_path: Path) -> None:
    async def first() -> str:
        async with TestClient(TestServer(study_app(tmp_path))) as client:
            return await issued_participant(client)

    me = run(first())

    async def second() -> int:
        async with TestClient(TestServer(study_app(tmp_path))) as client:
            return (await client.post("/api/study/ratings", json=rating(me))).status

    assert run(second()) == 200


# ----------------------------------------------------------------------------- slowloris


async def _first_bytes(reader: asyncio.StreamReader, wait_s: float) -> bytes | None:
    """What the server sent (b"" when it closed the connection), or None if it sent nothing yet."""
    try:
        return await asyncio.wait_for(reader.read(100), wait_s)
    except asyncio.TimeoutError:
        return None
    except ConnectionError:  # closed with a reset (an aborted connection)
        return b""


def test_slow_headers_are_cut_off_and_the_server_keeps_answering(tmp_path: Path) -> None:
    """30 sockets trickle headers at a server capped at 20 connections: 10 get a 503 at once, the
    20 are closed at the header deadline, and a normal request then gets its page."""
    limits = ServeLimits(header_timeout_s=1.0, max_connections=20, max_connections_per_client=20)

    async def go() -> None:
        running = await start(play_app(tmp_path), "127.0.0.1", 0, limits)
        try:
            socks = [await asyncio.open_connection("127.0.0.1", running.port) for _ in range(30)]
            first = await asyncio.gather(*(_first_bytes(reader, 0.2) for reader, _ in socks))
            refused = [b for b in first if b is not None]
            assert len(refused) == 10
            assert all(b.startswith(b"HTTP/1.1 503") for b in refused)
            admitted = [pair for pair, b in zip(socks, first) if b is None]
            for _, writer in admitted:
                writer.write(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-a: a")  # never finished
            ends = await asyncio.gather(*(_first_bytes(reader, 5.0) for reader, _ in admitted))
            assert ends == [b""] * 20  # each closed at the deadline, nothing sent
            assert running.connections.total == 0
            async with ClientSession() as session:
                r = await session.get(f"http://127.0.0.1:{running.port}/api/layouts")
                assert r.status == 200
            for _, writer in socks:
                writer.close()
        finally:
            await running.close()

    run(go())


def test_each_request_gets_its_own_connection(tmp_path: Path) -> None:
    """No keep-alive: a second request cannot trickle in on a connection past the header deadline."""

    async def go() -> None:
        running = await start(play_app(tmp_path), "127.0.0.1", 0)
        try:
            async with ClientSession() as session:
                r = await session.get(f"http://127.0.0.1:{running.port}/api/layouts")
                assert r.headers["Connection"].lower() == "close"
                page = await session.get(f"http://127.0.0.1:{running.port}/static/game.js")
                assert page.status == 200
                assert page.headers["Connection"].lower() == "close"
        finally:
            await running.close()

    run(go())


def test_a_game_plays_over_the_watched_connection(tmp_path: Path) -> None:
    """The connection watch stays out of a websocket's way once its handshake is in."""
    limits = ServeLimits(header_timeout_s=0.3)

    async def go() -> None:
        app = play_app(tmp_path)
        running = await start(app, "127.0.0.1", 0, limits)
        try:
            async with ClientSession() as session:
                page = await session.get(f"http://127.0.0.1:{running.port}/", allow_redirects=False)
                sid = URL(page.headers["Location"]).query["session"]
                ws = await session.ws_connect(f"http://127.0.0.1:{running.port}/ws?session={sid}")
                await ws.send_json({"type": "join"})
                kinds = set()
                while "tick" not in kinds:
                    kinds.add(json.loads((await ws.receive(timeout=5)).data)["type"])
                await asyncio.sleep(0.5)  # past the header deadline: the socket is not cut
                await ws.send_json({"type": "ping"})
                while json.loads((await ws.receive(timeout=5)).data)["type"] != "pong":
                    pass
                await ws.close()
        finally:
            await running.close()

    run(go())


def test_repeated_warnings_are_rate_limited() -> None:
    now = [0.0]
    flt = RateLimitedFilter(10.0, clock=lambda: now[0])

    def record(msg: str) -> logging.LogRecord:
        return logging.LogRecord("asyncio", logging.ERROR, __file__, 1, msg, None, None)

    passed = [flt.filter(record("socket.accept() out of system resource\nsocket: <fd 5>")) for _ in range(10_000)]
    assert sum(passed) == 1
    assert flt.filter(record("another message")) is True
    now[0] = 11.0
    later = record("socket.accept() out of system resource\nsocket: <fd 9>")
    assert flt.filter(later) is True
    assert "9999 more like this in the last 10 s not logged" in later.getMessage()


def test_the_access_log_never_shows_the_token(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    access = Access.for_host("127.0.0.1", token="sekrit-token-123")

    async def go() -> None:
        running = await start(play_app(tmp_path, access=access), "127.0.0.1", 0)
        try:
            async with ClientSession() as session:
                r = await session.get(f"http://127.0.0.1:{running.port}/?token=sekrit-token-123", allow_redirects=False)
                assert r.status == 302
        finally:
            await running.close()

    with caplog.at_level(logging.DEBUG):
        run(go())
    assert '"GET /" 302' in caplog.text
    assert "sekrit-token-123" not in caplog.text


# ----------------------------------------------------------------------------- play stops and says so


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_play_says_it_stopped_on_a_signal(tmp_path: Path, sig: signal.Signals) -> None:
    port = _free_port()
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    command = [
        sys.executable,
        "-c",
        "import sys; from overcooked_pz.cli import main; sys.exit(main())",
        "play",
        "--port",
        str(port),
        "--db",
        str(tmp_path / "g.sqlite"),
    ]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert proc.stdout is not None
        banner = proc.stdout.readline()
        assert "overcooked-pz play: open http://127.0.0.1:" in banner
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:  # wait until it listens
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.1)
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0
    assert f"overcooked-pz play: stopped on {sig.name}; 0 game(s) in {tmp_path / 'g.sqlite'}" in out
    assert "Traceback" not in err


# ----------------------------------------------------------------------------- export and report


def _recorded_games(db: Path, n: int) -> None:
    layout = load_layout("cramped_room")
    state = initial_state(layout).to_dict()
    recorder = Recorder(db)
    for k in range(n):
        meta = GameMeta(f"session-{k}", "cramped_room", "stay", {}, 0, 1, 6.0, 2, k + 1)
        game = recorder.start_game(meta, state)
        recorder.record_tick(game, 1, state, [4, 4], 0.0, [0.0, 0.0])
        recorder.finish_game(game, "finished", 1, {"score": 0.0})
    recorder.close()


def test_export_of_a_file_that_is_not_sqlite_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    fake = tmp_path / "games.sqlite"
    fake.write_text("these are not the games you are looking for\n" * 20)
    assert main(["play", "export", str(fake), "--out", str(tmp_path / "out.jsonl")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"overcooked-pz play: error: {fake}: not a SQLite database (file is not a database)"


def test_export_skips_one_bad_game_and_exports_the_good_ones(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    db = tmp_path / "games.sqlite"
    _recorded_games(db, 3)
    with sqlite3.connect(db) as con:
        con.execute("UPDATE ticks SET state='{broken' WHERE game_id=2 AND tick=1")
    out = tmp_path / "out.jsonl"
    assert main(["play", "export", str(db), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert [json.loads(line)["game_id"] for line in out.read_text().splitlines()] == [1, 3]
    skipped = captured.err.strip().splitlines()
    assert len(skipped) == 1
    assert skipped[0].startswith(f"overcooked-pz play export: skipped game 2 of {db}: unreadable (JSONDecodeError")
    assert "1 unreadable game(s) skipped" in captured.out


def test_study_report_on_a_file_that_is_not_sqlite_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fake = tmp_path / "study.sqlite"
    fake.write_bytes(os.urandom(4096))
    assert main(["study", "report", "--db", str(fake)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"overcooked-pz study: error: {fake}: not a SQLite database")
    assert "\n" not in err


def test_study_report_skips_a_bad_row_and_reports_the_rest(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    db = tmp_path / "study.sqlite"
    store = StudyStore(db)
    store.save_items([StudyItem("frame-0", b"", "Bring a dish.", "a kitchen")])
    store.rate("pa", "frame-0", 4, 5)
    store.rate("pb", "frame-0", 2, 3)
    store.close()
    with sqlite3.connect(db) as con:
        con.execute("PRAGMA ignore_check_constraints=ON")
        con.execute("INSERT INTO ratings VALUES ('pc', 'frame-0', 'abc', 9, 0)")
    assert main(["study", "report", "--db", str(db), "--out", str(tmp_path / "report")]) == 0
    captured = capsys.readouterr()
    assert captured.err.strip() == (
        "overcooked-pz study report: skipped rating of item 'frame-0' by 'pc': scores 'abc', 9 are not integers 1..5"
    )
    assert "| frame-0 | 2 | 3.00 (1.41) | 4.00 (1.41) | Bring a dish. |" in captured.out
