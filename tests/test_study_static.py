"""The study page's script, run in Node against a stub DOM: the grid gets its cell coordinates."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

STUDY_JS = Path(__file__).resolve().parents[1] / "overcooked_pz" / "web" / "static" / "study.js"
NODE = shutil.which("node")

HARNESS = r"""
const fs = require("fs");
const elements = {};
function element(id) {
  if (!elements[id]) {
    elements[id] = {
      id, children: [], style: {}, textContent: "", hidden: false,
      append(...xs) { this.children.push(...xs); },
      replaceChildren() { this.children = []; },
      querySelector() { return element(id + ".scale"); },
      addEventListener() {}, reset() {},
    };
  }
  return elements[id];
}
const TILE = 56, W = %(width)d, H = %(height)d;
global.window = { location: { search: "?participant=p1" } };
global.document = {
  getElementById: element,
  createElement(tag) {
    if (tag === "canvas") {
      return { getContext: () => ({ drawImage() {}, getImageData: (x, y) => ({ data: y >= H * TILE ? [44, 46, 54, 255] : [176, 132, 88, 255] }) }) };
    }
    return { style: {}, textContent: "", append() {} };
  },
  createTextNode: (t) => t,
};
global.fetch = async () => ({ json: async () => ({ questions: {}, items: [{ id: "a", image: "/a.png", instruction: "i", description: "d" }], rated: [] }) });
eval(fs.readFileSync(process.argv[2], "utf8"));
setTimeout(() => {
  const img = element("frame");
  img.naturalWidth = W * TILE; img.naturalHeight = H * TILE + 70;
  img.onload();
  const text = (id) => element(id).children.map((c) => c.textContent);
  console.log(JSON.stringify({ cols: text("coord-cols"), rows: text("coord-rows"), left: element("coord-cols").children.map((c) => c.style.left), note: element("coord-note").textContent }));
}, 10);
"""


@pytest.mark.skipif(NODE is None, reason="needs node to run the page's script")
def test_study_grid_shows_column_and_row_numbers(tmp_path: Path) -> None:
    script = tmp_path / "harness.js"
    script.write_text(HARNESS % {"width": 7, "height": 5})
    done = subprocess.run([NODE, str(script), str(STUDY_JS)], capture_output=True, text=True, timeout=30)
    assert done.returncode == 0, done.stderr
    shown = json.loads(done.stdout)
    assert (shown["cols"], shown["rows"]) == ([str(x) for x in range(7)], [str(y) for y in range(5)])


@pytest.mark.skipif(NODE is None, reason="needs node to run the page's script")
def test_study_column_numbers_sit_over_cell_centres(tmp_path: Path) -> None:
    script = tmp_path / "harness.js"
    script.write_text(HARNESS % {"width": 4, "height": 3})
    done = subprocess.run([NODE, str(script), str(STUDY_JS)], capture_output=True, text=True, timeout=30)
    assert json.loads(done.stdout)["left"] == ["12.5%", "37.5%", "62.5%", "87.5%"]
