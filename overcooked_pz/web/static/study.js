// The study page: one frame at a time, two 1-5 scales, ratings posted to the server.
"use strict";

(function () {
  const params = new URLSearchParams(window.location.search);
  const participant = params.get("participant");
  const el = (id) => document.getElementById(id);
  const study = { items: [], index: 0, rated: new Set() };
  window.overcookedStudy = study;

  function buildScale(name) {
    const scale = el(name).querySelector(".scale");
    for (let v = 1; v <= 5; v++) {
      const label = document.createElement("label");
      const input = document.createElement("input");
      input.type = "radio"; input.name = name; input.value = String(v); input.required = true;
      label.append(input, document.createTextNode(String(v)));
      scale.append(label);
    }
    const end = document.createElement("span");
    end.className = "end"; end.textContent = "5 completely";
    scale.append(end);
  }

  // The server draws each frame at TILE pixels a cell (overcooked_pz/web/study.py, png_bytes) with
  // the status bar below the grid; an item may say its own "tile", "width" and "height" instead.
  const TILE = 56;
  const BAR = [44, 46, 54]; // the status bar's fill (render.py DEFAULT_COLORS["bar"])

  // Grid rows: the first TILE-aligned row whose left edge has the bar's colour starts the bar.
  function gridRows(img, tile) {
    const canvas = document.createElement("canvas");
    canvas.width = 2; canvas.height = img.naturalHeight;
    const ctx = canvas.getContext("2d");
    ctx.drawImage(img, 0, 0);
    for (let y = 0; y * tile < img.naturalHeight; y++) {
      const [r, g, b] = ctx.getImageData(0, y * tile + 1, 1, 1).data;
      if (Math.abs(r - BAR[0]) + Math.abs(g - BAR[1]) + Math.abs(b - BAR[2]) < 6) return y;
    }
    return Math.floor(img.naturalHeight / tile);
  }

  function labels(box, count, along, step, total) {
    box.replaceChildren();
    for (let i = 0; i < count; i++) {
      const span = document.createElement("span");
      span.textContent = String(i);
      span.style[along] = `${((i + 0.5) * step * 100) / total}%`;
      box.append(span);
    }
  }

  // Column numbers (x) above the grid, row numbers (y) beside it, so "[5, 3]" can be found.
  function drawCoordinates(item) {
    const img = el("frame");
    const tile = item.tile || TILE;
    const width = item.width || Math.round(img.naturalWidth / tile);
    const height = item.height || gridRows(img, tile);
    labels(el("coord-cols"), width, "left", tile, img.naturalWidth);
    labels(el("coord-rows"), height, "top", tile, img.naturalHeight);
    el("coord-note").textContent = "Locations are [x, y]: x is the column (numbers above), y the row (numbers at the left), from 0.";
    study.grid = { width, height };
  }

  function show() {
    while (study.index < study.items.length && study.rated.has(study.items[study.index].id)) study.index++;
    if (study.index >= study.items.length) {
      el("item").hidden = true; el("done").hidden = false;
      el("progress").textContent = `${study.items.length} of ${study.items.length} rated`;
      return;
    }
    const item = study.items[study.index];
    el("item").hidden = false;
    el("frame").onload = () => drawCoordinates(item);
    el("frame").src = item.image;
    el("description").textContent = item.description;
    el("instruction").textContent = item.instruction;
    el("progress").textContent = `Frame ${study.rated.size + 1} of ${study.items.length}`;
    el("rating-form").reset();
    el("error").textContent = "";
  }

  async function submit(event) {
    event.preventDefault();
    const form = new FormData(el("rating-form"));
    const item = study.items[study.index];
    const body = { participant, item: item.id };
    for (const scale of ["reasonability", "consistency"]) {
      const value = form.get(scale);
      if (!value) { el("error").textContent = "Please answer both questions."; return; }
      body[scale] = Number(value);
    }
    const response = await fetch("/api/study/ratings", {
      method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
    });
    const answer = await response.json();
    if (!answer.ok) { el("error").textContent = answer.error; return; }
    study.rated = new Set(answer.rated);
    show();
  }

  async function start() {
    el("participant").textContent = participant;
    buildScale("reasonability"); buildScale("consistency");
    const response = await fetch(`/api/study/items?participant=${encodeURIComponent(participant)}`);
    const data = await response.json();
    el("q-reasonability").textContent = data.questions.reasonability;
    el("q-consistency").textContent = data.questions.consistency;
    study.items = data.items;
    study.rated = new Set(data.rated);
    el("rating-form").addEventListener("submit", submit);
    show();
  }

  start();
})();
