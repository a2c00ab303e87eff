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

  function show() {
    while (study.index < study.items.length && study.rated.has(study.items[study.index].id)) study.index++;
    if (study.index >= study.items.length) {
      el("item").hidden = true; el("done").hidden = false;
      el("progress").textContent = `${study.items.length} of ${study.items.length} rated`;
      return;
    }
    const item = study.items[study.index];
    el("item").hidden = false;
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
