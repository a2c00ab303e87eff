"""The play and study servers against other web pages and careless exposure (issue 13): Origin
checks, JSON-only POSTs, idle sockets that never join, sessions per client, the access token
beyond loopback, deeply nested frames, and games cut off by a crash marked ``aborted``."""

from __future__ import annotations

import asyncio
import json
import logging
import sqlite3
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("aiohttp")

from aiohttp import WSMsgType, WSServerHandshakeError  # noqa: E402
from aiohttp.test_utils import TestClient, TestServer  # noqa: E402
from yarl import URL  # noqa: E402

from baselines import StayAgent  # noqa: E402
from overcooked_pz.cli import main  # noqa: E402
from overcooked_pz.web.games import GameConfig  # noqa: E402
from overcooked_pz.web.guard import Access, banner_url, is_loopback  # noqa: E402
from overcooked_pz.web.recording import Recorder  # noqa: E402
from overcooked_pz.web.server import HUB_KEY, ServerConfig, make_app  # noqa: E402

EVIL = "http://evil.example"


def run(coro: Any) -> Any:
    return asyncio.run(asyncio.wait_for(coro, 30))


def app(tmp_path: Path, **config: Any) -> Any:
    game = GameConfig(layout="cramped_room", partner="test", tick_hz=30.0, horizon=30)
    return make_app(ServerConfig(game, db_path=str(tmp_path / "games.sqlite"), **config), StayAgent)


def issued(client: TestClient, label: str) -> str:
    """The session id the server would issue for ``label`` (ids are signed by the server)."""
    return client.server.app[HUB_KEY].ids.sign(label)


async def issued_participant(client: TestClient) -> str:
    """A participant id as a person gets one: ``/study`` redirects to it."""
    r = await client.get("/study", allow_redirects=False)
    return str(URL(r.headers["Location"]).query["participant"])


async def next_frame(ws: Any, kind: str) -> dict[str, Any]:
    while True:
        msg = await ws.receive(timeout=5)
        assert msg.type == WSMsgType.TEXT, f"socket ended: {msg.type}"
        data = json.loads(msg.data)
        if data["type"] == kind:
            return data


def test_a_foreign_page_cannot_open_a_game_socket(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path))) as client:
            with pytest.raises(WSServerHandshakeError, match="403"):
                await client.ws_connect(f"/ws?session={issued(client, 'session-evil1')}", headers={"Origin": EVIL})
            own = f"http://{client.host}:{client.port}"
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-own01')}", headers={"Origin": own})
            await ws.send_json({"type": "join"})
            assert (await next_frame(ws, "hello"))["type"] == "hello"

    run(go())


def test_allow_origin_widens_the_check(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path, access=Access(frozenset({EVIL}))))) as client:
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-lab01')}", headers={"Origin": EVIL})
            await ws.send_json({"type": "ping"})
            assert (await next_frame(ws, "pong"))["type"] == "pong"

    run(go())


def test_study_posts_need_the_same_origin_and_json(tmp_path: Path) -> None:
    from overcooked_pz.web.study import StudyConfig, StudyItem, make_study_app

    items = [StudyItem("frame-0", b"\x89PNG", "Bring a dish.", "a kitchen")]

    async def go() -> None:
        study = make_study_app(StudyConfig("unused", str(tmp_path / "study.sqlite")), items)
        async with TestClient(TestServer(study)) as client:
            me = await issued_participant(client)
            body = json.dumps({"participant": me, "item": "frame-0", "reasonability": 5, "consistency": 5})
            cross = await client.post(
                "/api/study/ratings", data=body, headers={"Origin": EVIL, "Content-Type": "text/plain"}
            )
            assert cross.status == 403
            assert "cross-origin request from http://evil.example refused" in (await cross.json())["error"]
            plain = await client.post("/api/study/ratings", data=body, headers={"Content-Type": "text/plain"})
            assert plain.status == 415
            ok = await client.post("/api/study/ratings", data=body, headers={"Content-Type": "application/json"})
            assert (await ok.json())["ok"] is True

    run(go())


def test_sockets_that_never_join_are_closed_within_seconds(tmp_path: Path) -> None:
    async def go() -> None:
        server = app(tmp_path, join_timeout_s=0.3, max_sessions=3)
        async with TestClient(TestServer(server)) as client:
            idle = [await client.ws_connect(f"/ws?session={issued(client, f'session-idle{k}')}") for k in range(3)]
            assert len(server[HUB_KEY].sessions) == 3
            error = await next_frame(idle[0], "error")
            assert error["error"] == "no join frame in time: connection closed (reload the page)"
            await asyncio.sleep(0.5)
            assert server[HUB_KEY].sessions == {}
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-visitor')}")  # not locked out
            await ws.send_json({"type": "join"})
            assert (await next_frame(ws, "hello"))["type"] == "hello"

    run(go())


def test_one_client_cannot_hold_every_session(tmp_path: Path) -> None:
    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path, max_sessions_per_client=2))) as client:
            for k in range(2):
                ws = await client.ws_connect(f"/ws?session={issued(client, f'session-tab{k}')}")
                await ws.send_json({"type": "join"})
                await next_frame(ws, "hello")
            third = await client.ws_connect(f"/ws?session={issued(client, 'session-tab2')}")
            error = await next_frame(third, "error")
            assert error["error"] == "too many sessions from your address (at most 2); close a tab"

    run(go())


def test_deeply_nested_frame_is_answered_like_any_malformed_frame(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path))) as client:
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-deep1')}")
            await ws.send_json({"type": "join"})
            await next_frame(ws, "hello")
            await ws.send_str("[" * 3000 + "]" * 1000)
            assert (await next_frame(ws, "error"))["error"] == "frame is not valid JSON"
            await ws.send_json({"type": "ping"})
            await next_frame(ws, "pong")

    with caplog.at_level(logging.ERROR):
        run(go())
    assert [r for r in caplog.records if "RecursionError" in (r.exc_text or r.getMessage())] == []
    assert [r for r in caplog.records if r.exc_info] == []


def test_beyond_loopback_the_token_is_required(tmp_path: Path) -> None:
    access = Access.for_host("0.0.0.0")
    assert access.token is not None
    assert Access.for_host("127.0.0.1").token is None
    assert is_loopback("::1")
    url, warning = banner_url("0.0.0.0", 8000, "/", access)
    assert url.endswith(f":8000/?token={access.token}")
    assert not url.startswith("http://0.0.0.0")
    assert warning is not None
    assert "reachable from other machines" in warning

    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path, access=access))) as client:
            assert (await client.get("/", allow_redirects=False)).status == 403
            with pytest.raises(WSServerHandshakeError, match="403"):
                await client.ws_connect(f"/ws?session={issued(client, 'session-notok')}")
            wrong = await client.get("/?token=guess", allow_redirects=False)
            assert wrong.status == 403
            redirect = await client.get(f"/?token={access.token}", allow_redirects=False)
            assert redirect.status == 302
            assert f"token={access.token}" in redirect.headers["Location"]
            page = await client.get(redirect.headers["Location"])
            assert page.status == 200
            assert page.cookies["opz_token"].value == access.token
            ws = await client.ws_connect(
                f"/ws?session={issued(client, 'session-token')}"
            )  # the page's cookie carries the token
            await ws.send_json({"type": "ping"})
            assert (await next_frame(ws, "pong"))["type"] == "pong"

    run(go())


def test_games_cut_off_by_a_crash_are_aborted_and_exported_on_request(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    async def go() -> None:
        async with TestClient(TestServer(app(tmp_path))) as client:
            ws = await client.ws_connect(f"/ws?session={issued(client, 'session-crash')}")
            await ws.send_json({"type": "join"})
            for _ in range(3):
                await next_frame(ws, "tick")

    run(go())
    db_path = tmp_path / "games.sqlite"
    with sqlite3.connect(db_path) as db:  # what a kill -9 leaves: the game row still 'running'
        db.execute("UPDATE games SET status='running'")
    recorder = Recorder(db_path)
    recorder.close()
    assert recorder.aborted == 1
    with sqlite3.connect(db_path) as db:
        assert [r[0] for r in db.execute("SELECT status FROM games")] == ["aborted"]
    out = tmp_path / "games.jsonl"
    assert main(["play", "export", str(db_path), "--out", str(out)]) == 0
    assert "wrote 0 game(s)" in capsys.readouterr().out
    assert main(["play", "export", str(db_path), "--out", str(out), "--include-aborted"]) == 0
    assert capsys.readouterr().out.startswith(f"wrote 1 game(s) to {out}")
    assert json.loads(out.read_text().splitlines()[0])["status"] == "aborted"
