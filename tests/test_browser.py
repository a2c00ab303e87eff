"""The play and study pages in a real browser (Debian's Chromium driven by Playwright).

Needs ``pip install playwright`` and ``apt-get install -y chromium``; never ``playwright install``
(it downloads a browser build). Skipped, with the reason, when either is missing.
"""

from __future__ import annotations

import asyncio
import os
import re
import shutil
import sqlite3
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = os.environ.get("OVERCOOKED_PZ_CHROMIUM", "/usr/bin/chromium")
if not Path(CHROMIUM).exists():
    pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install -y chromium)", allow_module_level=True)
pytest.importorskip("aiohttp", reason="the web extra is not installed (pip install aiohttp)")
sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install playwright)")

from aiohttp import web  # noqa: E402

from overcooked_pz.layout import load_layout  # noqa: E402
from overcooked_pz.policy import Policy  # noqa: E402
from overcooked_pz.state import OvercookedState  # noqa: E402
from overcooked_pz.web.games import GameConfig  # noqa: E402
from overcooked_pz.web.server import ServerConfig, make_app  # noqa: E402
from overcooked_pz.web.study import StudyConfig, make_study_app  # noqa: E402

LAUNCH_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
INSTRUCTION = "Please fetch a dish from the dispenser."


class PacingAgent(Policy):
    """Paces east and west (so its moves show) and sends one instruction and one notice."""

    name = "pacing"

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        # The first decision at tick >= 4 (a loaded machine may skip the state of tick 4 itself).
        if state.timestep >= 4 and not self.stats.counters.get("instructions_sent"):
            self.send(INSTRUCTION, "instruction", state.timestep, action="pickup", item="dish")
            self.send("I will adapt to location [2, 2].", "notice", state.timestep, action="adapt_to", cell=[2, 2])
        return 2 if state.timestep % 4 < 2 else 3


class ServerThread:
    """An aiohttp application on 127.0.0.1, a free port, in its own thread and event loop."""

    def __init__(self, app_factory: Callable[[], web.Application]) -> None:
        self.app_factory = app_factory
        self.loop = asyncio.new_event_loop()
        self.port = 0
        self._ready = threading.Event()
        self._runner: web.AppRunner | None = None
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        asyncio.set_event_loop(self.loop)
        self.loop.run_until_complete(self._start())
        self._ready.set()
        self.loop.run_forever()

    async def _start(self) -> None:
        self._runner = web.AppRunner(self.app_factory())
        await self._runner.setup()
        site = web.TCPSite(self._runner, "127.0.0.1", 0)
        await site.start()
        self.port = self._runner.addresses[0][1]

    def __enter__(self) -> ServerThread:
        self._thread.start()
        assert self._ready.wait(20), "server did not start"
        return self

    def __exit__(self, *exc: object) -> None:
        assert self._runner is not None
        asyncio.run_coroutine_threadsafe(self._runner.cleanup(), self.loop).result(20)
        self.loop.call_soon_threadsafe(self.loop.stop)
        self._thread.join(20)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=LAUNCH_ARGS, headless=True)
        yield b
        b.close()


def _player(page: Any, index: int) -> list[int]:
    return page.evaluate(f"window.overcookedView.game.state.players[{index}].position")


def test_play_page_moves_the_player_shows_the_agent_and_its_instructions(tmp_path: Path, browser: Any) -> None:
    db = tmp_path / "games.sqlite"
    config = ServerConfig(GameConfig("cramped_room", "pacing", tick_hz=10.0, horizon=3000), db_path=str(db))
    with ServerThread(lambda: make_app(config, PacingAgent)) as server:
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.set_default_timeout(10_000)
        page.goto(server.url + "/")
        assert "session=" in page.url
        page.wait_for_function("window.overcookedView.game !== null && window.overcookedView.game.tick > 0")
        assert _player(page, 1) == [3, 1]
        agent_start = _player(page, 0)

        page.keyboard.press("ArrowLeft")
        page.wait_for_function("JSON.stringify(window.overcookedView.game.state.players[1].position) === '[2,1]'")
        page.keyboard.press("ArrowRight")
        page.wait_for_function("JSON.stringify(window.overcookedView.game.state.players[1].position) === '[3,1]'")
        page.wait_for_function(
            f"JSON.stringify(window.overcookedView.game.state.players[0].position) !== '{agent_start}'.replace(/ /g, '')"
        )

        instruction = page.locator(".msg.agent.instruction")
        instruction.wait_for()
        assert INSTRUCTION in instruction.inner_text()
        assert re.search(r"tick \d+", instruction.inner_text())
        assert "adapt" in page.locator(".msg.agent.notice").inner_text()

        page.get_by_role("button", name="OK").click()
        page.locator(".msg.human", has_text="OK").wait_for()
        page.fill("#chat-input", "I will get the dish")
        page.press("#chat-input", "Enter")
        page.locator(".msg.human", has_text="I will get the dish").wait_for()
        assert page.locator("#conn").inner_text() == "connected"
        page.screenshot(path=str(tmp_path / "play.png"))
        if os.environ.get("OVERCOOKED_PZ_SCREENSHOTS"):
            shutil.copy(tmp_path / "play.png", Path(os.environ["OVERCOOKED_PZ_SCREENSHOTS"]) / "play.png")

        session = page.url.split("session=")[1].split("&")[0]
        page.reload()  # a reload is a reconnect: the same game comes back
        page.wait_for_function("window.overcookedView.game !== null")
        assert page.locator(".msg.agent.instruction").count() == 1
        assert session in page.url
        page.close()

    con = sqlite3.connect(db)
    games = con.execute("SELECT id, session, layout FROM games").fetchall()
    assert len(games) == 1
    assert games[0][1:] == (session, "cramped_room")
    texts = [r[0] for r in con.execute("SELECT text FROM messages WHERE role='human' ORDER BY id")]
    assert texts == ["OK", "I will get the dish"]
    moves = [r[0] for r in con.execute("SELECT actions FROM ticks WHERE actions IS NOT NULL")]
    assert any(a.endswith(",3]") for a in moves)  # west
    assert any(a.endswith(",2]") for a in moves)  # east


def test_study_page_stores_a_rating(tmp_path: Path, browser: Any) -> None:
    from overcooked_pz.adaptation.frame import Situation, make_frame, save_frame
    from overcooked_pz.rules import initial_state

    layout = load_layout("cramped_room")
    situation = Situation.from_game(layout, initial_state(layout))
    frame = make_frame("start", layout, situation.state, situation.goals, expected={"instruction": INSTRUCTION})
    save_frame(frame, tmp_path / "frames" / "start.yaml")
    db = tmp_path / "study.sqlite"
    config = StudyConfig(str(tmp_path / "frames"), str(db))
    with ServerThread(lambda: make_study_app(config)) as server:
        page = browser.new_page()
        page.set_default_timeout(10_000)
        page.goto(server.url + "/study?participant=tester1")  # made up: the server issues its own instead
        page.locator("#instruction", has_text=INSTRUCTION).wait_for()
        issued = page.url.split("participant=")[1].split("&")[0]
        page.wait_for_function("document.getElementById('frame').naturalWidth > 0")
        page.locator("#reasonability input[value='4']").check()
        page.locator("#consistency input[value='5']").check()
        page.click("#submit")
        page.locator("#done").wait_for()
        page.close()
    rows = sqlite3.connect(db).execute("SELECT participant, item, reasonability, consistency FROM ratings").fetchall()
    assert issued != "tester1"
    assert rows == [(issued, "start", 4, 5)]
