// The play page: draws the kitchen from the server's state JSON, sends key presses and
// messages, and reconnects with the same session id when the connection drops.
"use strict";

(function () {
  const COLORS = {
    floor: "#eee6d6", floorLine: "#ded4c0", counter: "#b08458", counterEdge: "#785636",
    onion: "#e2aa34", onionDark: "#a07018", tomato: "#d63026", tomatoDark: "#8c1812", leaf: "#409638",
    dish: "#fafafa", dishRim: "#9696a0", onionBox: "#f6dea0", tomatoBox: "#f0b0a8", dishBox: "#ced6e2",
    pot: "#404248", potRim: "#1e1e22", serving: "#76ba80", servingInner: "#bce4be", ready: "#46d25a",
    progressBg: "#282828", progress: "#f5a028", outline: "#18181c",
    agents: ["#2c68e0", "#2eaa48", "#ec781e", "#9646be"],
  };
  const KEY_ACTIONS = {
    ArrowUp: "north", ArrowDown: "south", ArrowRight: "east", ArrowLeft: "west",
    " ": "interact", Spacebar: "interact",
  };
  const params = new URLSearchParams(window.location.search);
  const session = params.get("session");
  const requestedLayout = params.get("layout");
  const canvas = document.getElementById("kitchen");
  const ctx = canvas.getContext("2d");
  const el = (id) => document.getElementById(id);

  const view = { game: null, tile: 64, socket: null, retry: 0, messages: 0 };
  window.overcookedView = view; // read by the browser test and handy in the console

  // ------------------------------------------------------------------ drawing
  function circle(x, y, r, fill, stroke) {
    ctx.beginPath();
    ctx.arc(x, y, r, 0, Math.PI * 2);
    ctx.fillStyle = fill;
    ctx.fill();
    if (stroke) { ctx.lineWidth = Math.max(1, r / 6); ctx.strokeStyle = stroke; ctx.stroke(); }
  }

  function drawIngredient(name, x, y, r) {
    if (name === "onion") {
      circle(x, y, r, COLORS.onion, COLORS.onionDark);
      ctx.strokeStyle = COLORS.leaf; ctx.lineWidth = Math.max(1, r / 4);
      ctx.beginPath(); ctx.moveTo(x, y - r); ctx.lineTo(x + r * 0.3, y - r * 1.4); ctx.stroke();
    } else if (name === "tomato") {
      circle(x, y, r, COLORS.tomato, COLORS.tomatoDark);
      circle(x, y - r * 0.85, r * 0.3, COLORS.leaf);
    }
  }

  function drawDish(x, y, r) {
    circle(x, y, r, COLORS.dish, COLORS.dishRim);
    ctx.beginPath(); ctx.arc(x, y, r * 0.6, 0, Math.PI * 2);
    ctx.strokeStyle = "#d8d8de"; ctx.lineWidth = 1; ctx.stroke();
  }

  function ingredientNames(soup) {
    return (soup._ingredients || soup.ingredients || []).map((i) => (typeof i === "string" ? i : i.name));
  }

  function drawIngredientDots(names, x, y, r) {
    const n = names.length;
    names.forEach((name, k) => {
      const angle = -Math.PI / 2 + (k * 2 * Math.PI) / Math.max(n, 1);
      const d = n > 1 ? r * 0.45 : 0;
      drawIngredient(name, x + d * Math.cos(angle), y + d * Math.sin(angle), r * 0.32);
    });
  }

  function drawObject(obj, x, y, r) {
    if (obj.name === "onion" || obj.name === "tomato") drawIngredient(obj.name, x, y, r * 0.6);
    else if (obj.name === "dish") drawDish(x, y, r);
    else if (obj.name === "soup") {
      drawDish(x, y, r);
      drawIngredientDots(ingredientNames(obj), x, y, r);
    }
  }

  function drawCounter(x0, y0, t) {
    ctx.fillStyle = COLORS.counter; ctx.fillRect(x0, y0, t, t);
    ctx.strokeStyle = COLORS.counterEdge; ctx.lineWidth = 2; ctx.strokeRect(x0 + 1, y0 + 1, t - 2, t - 2);
  }

  function drawDispenser(sym, x0, y0, t) {
    drawCounter(x0, y0, t);
    const box = { O: COLORS.onionBox, T: COLORS.tomatoBox, D: COLORS.dishBox }[sym];
    const m = t * 0.12;
    ctx.fillStyle = box; ctx.fillRect(x0 + m, y0 + m, t - 2 * m, t - 2 * m);
    const cx = x0 + t / 2, cy = y0 + t / 2;
    if (sym === "O") { drawIngredient("onion", cx - t * 0.15, cy + t * 0.08, t * 0.14); drawIngredient("onion", cx + t * 0.15, cy + t * 0.08, t * 0.14); }
    if (sym === "T") { drawIngredient("tomato", cx - t * 0.15, cy + t * 0.08, t * 0.14); drawIngredient("tomato", cx + t * 0.15, cy + t * 0.08, t * 0.14); }
    if (sym === "D") { drawDish(cx, cy + t * 0.05, t * 0.22); drawDish(cx, cy - t * 0.05, t * 0.22); }
  }

  function drawServing(x0, y0, t) {
    ctx.fillStyle = COLORS.serving; ctx.fillRect(x0, y0, t, t);
    const m = t * 0.14;
    ctx.fillStyle = COLORS.servingInner; ctx.fillRect(x0 + m, y0 + m, t - 2 * m, t - 2 * m);
    ctx.fillStyle = "#2e6b3a"; ctx.font = `bold ${Math.round(t * 0.2)}px system-ui, sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText("SERVE", x0 + t / 2, y0 + t / 2);
  }

  function drawPot(x0, y0, t, soup) {
    drawCounter(x0, y0, t);
    const cx = x0 + t / 2, cy = y0 + t / 2, r = t * 0.36;
    circle(cx, cy, r, COLORS.pot, COLORS.potRim);
    if (!soup) return;
    const names = ingredientNames(soup);
    drawIngredientDots(names, cx, cy, r);
    if (soup.is_ready) {
      ctx.lineWidth = Math.max(2, t * 0.06); ctx.strokeStyle = COLORS.ready;
      ctx.beginPath(); ctx.arc(cx, cy, r + 1, 0, Math.PI * 2); ctx.stroke();
      label("ready", cx, y0 + t * 0.12, t, COLORS.ready);
    } else if (soup.is_cooking) {
      const left = Math.max(0, soup.cook_time - soup.cooking_tick);
      const frac = soup.cook_time > 0 ? soup.cooking_tick / soup.cook_time : 0;
      const bw = t * 0.8, bh = t * 0.1, bx = x0 + t * 0.1, by = y0 + t * 0.86;
      ctx.fillStyle = COLORS.progressBg; ctx.fillRect(bx, by, bw, bh);
      ctx.fillStyle = COLORS.progress; ctx.fillRect(bx, by, bw * frac, bh);
      label(String(left), cx, y0 + t * 0.12, t, "#ffffff");
    } else {
      label(`${names.length}/3`, cx, y0 + t * 0.12, t, "#ffffff");
    }
  }

  function label(text, x, y, t, color) {
    ctx.font = `bold ${Math.round(t * 0.2)}px system-ui, sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.lineWidth = 3; ctx.strokeStyle = "rgba(0,0,0,.75)"; ctx.strokeText(text, x, y);
    ctx.fillStyle = color; ctx.fillText(text, x, y);
  }

  function drawPlayer(index, player, t, humanIndex) {
    const [px, py] = player.position, [fx, fy] = player.orientation;
    const cx = px * t + t / 2, cy = py * t + t / 2, r = t * 0.32;
    const color = COLORS.agents[index % COLORS.agents.length];
    // facing: a wedge pointing the way the player looks
    ctx.beginPath();
    ctx.moveTo(cx + fx * r * 1.45, cy + fy * r * 1.45);
    ctx.lineTo(cx + fy * r * 0.75 + fx * r * 0.4, cy - fx * r * 0.75 + fy * r * 0.4);
    ctx.lineTo(cx - fy * r * 0.75 + fx * r * 0.4, cy + fx * r * 0.75 + fy * r * 0.4);
    ctx.closePath(); ctx.fillStyle = color; ctx.fill();
    circle(cx, cy, r, color, COLORS.outline);
    ctx.fillStyle = "#ffffff"; ctx.font = `bold ${Math.round(t * (index === humanIndex ? 0.2 : 0.26))}px system-ui, sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText(index === humanIndex ? "YOU" : "R", cx, cy + 1);
    if (player.held_object) drawObject(player.held_object, cx + fx * r * 1.1, cy + fy * r * 1.1, t * 0.19);
  }

  function draw() {
    const game = view.game;
    if (!game) return;
    const { width, height, terrain } = game.layout;
    const t = view.tile;
    const state = game.state;
    const objects = new Map((state.objects || []).map((o) => [o.position.join(","), o]));
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const sym = terrain[y][x], x0 = x * t, y0 = y * t, obj = objects.get(`${x},${y}`);
        if (sym === " ") {
          ctx.fillStyle = COLORS.floor; ctx.fillRect(x0, y0, t, t);
          ctx.strokeStyle = COLORS.floorLine; ctx.lineWidth = 1; ctx.strokeRect(x0 + 0.5, y0 + 0.5, t - 1, t - 1);
        } else if (sym === "X") drawCounter(x0, y0, t);
        else if (sym === "O" || sym === "T" || sym === "D") drawDispenser(sym, x0, y0, t);
        else if (sym === "S") drawServing(x0, y0, t);
        else if (sym === "P") drawPot(x0, y0, t, obj);
        else drawCounter(x0, y0, t);
        if (obj && sym !== "P") drawObject(obj, x0 + t / 2, y0 + t / 2, t * 0.28);
      }
    }
    state.players.forEach((p, i) => drawPlayer(i, p, t, game.human_index));
  }

  function fitCanvas() {
    const game = view.game;
    if (!game) return;
    const maxW = Math.min(window.innerWidth - 460, 900), maxH = window.innerHeight - 200;
    const tile = Math.floor(Math.min(maxW / game.layout.width, maxH / game.layout.height, 96));
    view.tile = Math.max(32, tile);
    canvas.width = game.layout.width * view.tile;
    canvas.height = game.layout.height * view.tile;
    draw();
  }

  // ------------------------------------------------------------------ panel and HUD
  function hud(frame) {
    el("score").textContent = String(frame.score);
    el("deliveries").textContent = String(frame.deliveries);
    el("tick").textContent = String(frame.tick);
    const left = Math.max(0, Math.ceil(frame.time_left));
    el("time-left").textContent = `${Math.floor(left / 60)}:${String(left % 60).padStart(2, "0")}`;
  }

  function addMessage(m) {
    const li = document.createElement("li");
    li.className = `msg ${m.role} ${m.kind}`;
    const meta = document.createElement("span");
    meta.className = "meta";
    const who = m.role === "agent" ? (m.kind === "notice" ? "Robot (adapting)" : "Robot") : "You";
    meta.textContent = `${who} \u00b7 tick ${m.tick} \u00b7 ${Number(m.seconds).toFixed(1)} s`;
    const body = document.createElement("span");
    body.className = "text";
    body.textContent = m.text;
    li.append(meta, body);
    const list = el("messages");
    list.append(li);
    list.scrollTop = list.scrollHeight;
    view.messages += 1;
  }

  function system(text) {
    const li = document.createElement("li");
    li.className = "msg system";
    li.textContent = text;
    el("messages").append(li);
  }

  function showOver(show, frame) {
    el("overlay").classList.toggle("hidden", !show);
    if (show && frame) el("overlay-text").textContent = `You and the robot scored ${frame.score} (${frame.deliveries} soups).`;
  }

  function connState(name) {
    const c = el("conn");
    c.className = `conn ${name}`;
    c.textContent = { open: "connected", connecting: "connecting", closed: "reconnecting" }[name];
  }

  // ------------------------------------------------------------------ socket
  function send(payload) {
    if (view.socket && view.socket.readyState === WebSocket.OPEN) view.socket.send(JSON.stringify(payload));
  }

  function onFrame(data) {
    if (data.type === "hello") {
      view.game = data;
      el("messages").replaceChildren();
      view.messages = 0;
      data.messages.forEach(addMessage);
      if (data.resumed) system(`Resumed your game at tick ${data.tick}.`);
      hud(data);
      fitCanvas();
      showOver(data.status !== "running", data);
    } else if (data.type === "tick" && view.game) {
      Object.assign(view.game, data);
      hud(data);
      draw();
    } else if (data.type === "message") {
      addMessage(data.message);
    } else if (data.type === "over" && view.game) {
      showOver(true, data);
    } else if (data.type === "error") {
      el("error").textContent = data.error;
      setTimeout(() => { if (el("error").textContent === data.error) el("error").textContent = ""; }, 4000);
    }
  }

  function connect() {
    const proto = window.location.protocol === "https:" ? "wss" : "ws";
    const ws = new WebSocket(`${proto}://${window.location.host}/ws?session=${encodeURIComponent(session || "")}`);
    view.socket = ws;
    connState("connecting");
    ws.onopen = () => {
      view.retry = 0;
      connState("open");
      const join = { type: "join" };
      if (requestedLayout) join.layout = requestedLayout;
      ws.send(JSON.stringify(join));
    };
    ws.onmessage = (event) => {
      try { onFrame(JSON.parse(event.data)); } catch (err) { console.error(err); }
    };
    ws.onclose = () => {
      connState("closed");
      const delay = Math.min(5000, 300 * 2 ** view.retry++);
      setTimeout(connect, delay);
    };
  }

  // ------------------------------------------------------------------ input
  document.addEventListener("keydown", (event) => {
    if (event.target && event.target.id === "chat-input") return;
    const action = KEY_ACTIONS[event.key];
    if (!action) return;
    event.preventDefault();
    send({ type: "action", action });
  });
  document.querySelectorAll(".quick-btn").forEach((btn) =>
    btn.addEventListener("click", () => { send({ type: "chat", text: btn.dataset.text }); btn.blur(); }));
  el("chat-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const input = el("chat-input");
    const text = input.value.trim();
    if (text) send({ type: "chat", text });
    input.value = "";
    input.blur();
  });
  el("restart").addEventListener("click", () => send({ type: "restart" }));
  window.addEventListener("resize", fitCanvas);
  view.redraw = draw;

  connect();
})();
