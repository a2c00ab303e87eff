"""Carroll et al. 2019, Figure 4, on the batched kitchen: every agent beside the layout's held-out
human proxy in both seats (old dynamics, 400 ticks), the paired difference PPO_BC - PPO_SP, the
learning curves with the proxy, and the bar chart (docs/results/carroll.md).

    python scripts/carroll_reproduction.py evaluate [--layouts L ...] [--seeds 10] [--games 8]
    python scripts/carroll_reproduction.py curves [--games 8]      # the saved snapshots with the proxy
    python scripts/carroll_reproduction.py report                  # table, CSV and charts from the JSON

``evaluate`` keeps every finished (layout, agent) cell in its JSON file and skips it on a rerun
with the same settings, so an interrupted run loses nothing.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.layout import CLASSIC_LAYOUTS  # noqa: E402
from overcooked_pz.progress import Progress  # noqa: E402

LAYOUTS = CLASSIC_LAYOUTS
SHORT = {"cramped_room": "cramped", "asymmetric_advantages": "asymmetric", "coordination_ring": "ring",
         "forced_coordination": "forced", "counter_circuit_o_1order": "circuit"}  # fmt: skip
SHIPPED = Path(__file__).resolve().parents[1] / "baselines" / "ppo" / "checkpoints"
AGENTS = ("PPO_BC_SPinit", "PPO_SP_long", "PPO_BC_SPinit_seed1", "PPO_SP_long_seed1", "PPO_BC_30min", "PPO_SP", "PPO_BC",
          "BC", "GA", "stay", "random", "SAA", "MonTA", "MonTA_check", "MonTA_oracle_bc")  # fmt: skip
"""The table's agents (each + the human proxy), in the order of the table."""
PPO_AGENTS = {
    "PPO_SP": ("sp", "ppo_sp_{}"), "PPO_BC": ("bc", "ppo_bc_{}"),
    "PPO_SP_long": ("sp_long", "ppo_stage2_sp_{}"), "PPO_BC_SPinit": ("bc_spinit", "ppo_stage2_bc_{}"),
    "PPO_SP_long_seed1": ("sp_long_seed1", "ppo_stage2_sp_{}_seed1"),
    "PPO_BC_SPinit_seed1": ("bc_spinit_seed1", "ppo_stage2_bc_{}_seed1"),
    "PPO_BC_30min": ("bc_30min", "ppo_stage2_bc_{}_30min"),
}  # fmt: skip
"""A PPO agent's shipped folder suffix (``<layout>_<suffix>``) and its training run's folder."""
LABELS = {
    "PPO_BC_SPinit": "PPO_BC (SP-initialised)", "PPO_SP_long": "PPO_SP (trained on, same steps)",
    "PPO_SP": "PPO_SP (stage 1 alone; previous run)", "PPO_BC": "PPO_BC (from scratch, 8.5 min; previous run)",
    "MonTA": "MonTA (learned mode switch)", "PPO_BC_SPinit_seed1": "PPO_BC (SP-initialised), training seed 1",
    "PPO_SP_long_seed1": "PPO_SP (trained on), training seed 1",
    "PPO_BC_30min": "PPO_BC (SP-initialised, stage 2 x3: 30-min budget)", "SAA": "SAA (SmolLM2-135M picks each subtask)",
    "MonTA_check": "MonTA-check (mode switch, forward check with its partner library)",
    "MonTA_oracle_bc": "MonTA-oracle, BC model as its partner model (planning with a human model)",
}  # fmt: skip
PAIRS = {"paired_spinit": ("PPO_BC_SPinit", "PPO_SP_long"), "paired_spinit_seed1": ("PPO_BC_SPinit_seed1", "PPO_SP_long_seed1"),
         "paired_30min": ("PPO_BC_30min", "PPO_BC_SPinit"), "paired": ("PPO_BC", "PPO_SP")}  # fmt: skip
PAIR_LABELS = {"paired_spinit": "PPO_BC (SP-init) - PPO_SP (trained on)",
               "paired_spinit_seed1": "the same, training seed 1",
               "paired_30min": "PPO_BC stage 2 x3 (30-min budget) - PPO_BC (SP-init)",
               "paired": "PPO_BC - PPO_SP, previous run"}  # fmt: skip
"""The paired differences of the table: this run's headline, then the previous run's."""
MONTA = {"strategy": "modes", "mode_model": {"kind": "modes", "path": "monta/models/modes"}}
MONTA_CHECK = {**MONTA, "switch_check": "simulate", "switch_from": 10, "max_switches": 3}
"""MonTA's best learned configuration: the mode switch checked forward with its partner library
(``monta.partner_inference.LIBRARY``: on the classic layouts it holds ``bc``, learned from the 2019
train games only; the proxy is the test games')."""
MONTA_ORACLE_BC = {"decide": "simulate", "strategy": "simulate", "allow_oracle": True, "partner": "bc"}
"""MonTA-oracle with the BC model (train games) as the partner model its simulations play: Carroll
et al.'s "planning with a human model", here the learned model, not the proxy itself."""
SAA = {"backend": {"kind": "local", "model": "smollm2-135m", "dtype": "float32", "threads": 1}}
"""SAA as shipped (SmolLM2-135M-Instruct scoring the numbered subtasks, prompt saa_subtask_v1), fp32,
one torch thread. The tuned LoRA adapter (monta/models/subtask_adapter_v3) answers MonTA's free-text
subtask prompt, not SAA's numbered one, so SAA cannot use it."""
PARAMS = {"MonTA": MONTA, "MonTA_check": MONTA_CHECK, "MonTA_oracle_bc": MONTA_ORACLE_BC, "SAA": SAA}
"""The params of the rows played by a registered policy (``monta`` or ``saa``)."""
OWN_RUNS = ("PPO_BC_SPinit_seed1", "PPO_SP_long_seed1", "PPO_BC_30min", "SAA", "MonTA_check", "MonTA_oracle_bc")
"""Rows ``evaluate`` runs only when named: their own training runs, or a cost sized apart (fewer games)."""
FULL = (10, 16)
"""The table's default size: seeds x games per seed; a row of another size says its own in its label."""
CPU = Path("docs/results/carroll_cpu.tsv")
"""Per training run: ``name, user s, sys s, wall s`` (``/usr/bin/time``; scripts/carroll_stage2.sh)."""
RESULTS = Path("docs/results/carroll.json")
CURVES = Path("docs/results/carroll_curves.json")
BEGIN, END = "<!-- table: scripts/carroll_reproduction.py report -->", "<!-- end of table -->"
"""The markers between which ``report`` writes the table into the results page."""


def agent_spec(name: str, layout: str, policies: Path) -> tuple[str, dict[str, Any]]:
    """What :func:`baselines.ppo.proxy_eval.evaluate_agent` plays for a table row."""
    if name in PPO_AGENTS:
        suffix, run_name = PPO_AGENTS[name]
        shipped, run = policies / f"{layout}_{suffix}", policies / run_name.format(layout)  # shipped or a runs/ folder
        folder = shipped if shipped.exists() or not run.exists() else run
        return f"ppo:{os.path.relpath(folder) if folder.is_relative_to(Path.cwd()) else folder}", {}
    if name in PARAMS:
        return ("saa" if name == "SAA" else "monta"), PARAMS[name]
    return {"BC": "bc", "GA": "greedy", "stay": "stay", "random": "random"}[name], {}


def _read(path: Path) -> dict[str, Any]:
    if not path.exists():
        return {}
    from overcooked_pz.json_io import read_json

    data = read_json(path, "a results file")
    if not isinstance(data, dict):
        raise UserError(f"{path}: expected a JSON object of results; move it away to start afresh")
    return data


def _write(path: Path, data: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=1))
    tmp.replace(path)


def evaluate(args: argparse.Namespace) -> int:
    from baselines.ppo.proxy_eval import evaluate_agent, human_pairs, paired_difference

    out = Path(args.json)
    data = _read(out)
    cells = data.setdefault("cells", {})
    seeds = list(range(args.seeds))
    todo = [(la, a) for la in args.layouts for a in args.agents]
    settings = {"seeds": seeds, "games_per_seed": args.games, "horizon": 400, "old_dynamics": True}
    fresh = [(la, a) for la, a in todo if {k: cells.get(f"{la}/{a}", {}).get(k) for k in settings} != settings]
    progress = Progress.on_stderr(len(fresh) * args.seeds * 400, unit="ticks")
    for layout, name in fresh:
        spec, params = agent_spec(name, layout, Path(args.policies))
        progress.write(f"{layout}: {name} ({spec}) + human proxy, {args.seeds} seeds x {args.games} games")
        tag = f"{SHORT[layout]} {name}"
        started = time.process_time()
        result = evaluate_agent(spec, layout, seeds, args.games, params=params,
                                on_tick=lambda tag=tag: progress.update(1, postfix=tag))  # fmt: skip
        cpu_s = time.process_time() - started  # this process's CPU time: the cost of the cell's games
        cells[f"{layout}/{name}"] = {"name": name, **result, "cpu_s_per_game": round(cpu_s / len(seeds) / args.games, 2)}
        _write(out, data)
    progress.close()
    for layout in args.layouts:
        cells[f"{layout}/human pairs"] = {"name": "human pairs", **human_pairs(layout)}
        for key, (a, b) in PAIRS.items():
            first, second = cells.get(f"{layout}/{a}"), cells.get(f"{layout}/{b}")
            if first and second:
                data.setdefault(key, {})[layout] = paired_difference(first, second)
    _write(out, data)
    print(f"wrote {out}")
    return report(args)


def report(args: argparse.Namespace) -> int:
    """The markdown table, the CSV and the bar chart from the results JSON."""
    out = Path(args.json)
    data = _read(out)
    cells = data.get("cells", {})
    if not cells:
        raise UserError(f"{out}: no results yet; run the evaluate subcommand first")
    layouts = [la for la in LAYOUTS if any(k.startswith(la + "/") for k in cells)]
    rows = [*AGENTS, "human pairs"]
    with out.with_suffix(".csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["layout", "agent", "spec", "n", "games_per_seed", "mean", "ci95_low", "ci95_high", "agent_seat0", "agent_seat1"])
        for la in layouts:
            for name in rows:
                c = cells.get(f"{la}/{name}")
                if c:
                    s0, s1 = (c.get(k, {}).get("mean", "") for k in ("agent_seat0", "agent_seat1"))
                    w.writerow([la, name, c["agent"], c["both"]["n"], c.get("games_per_seed", ""), c["both"]["mean"], *c["both"]["ci95"], s0, s1])
    lines = ["| + human proxy | " + " | ".join(SHORT[la] for la in layouts) + " |",
             "|---|" + "---|" * len(layouts)]  # fmt: skip
    for name in rows:
        cols = []
        for la in layouts:
            c = cells.get(f"{la}/{name}")
            cols.append("-" if not c else f"{c['both']['mean']:.1f} [{c['both']['ci95'][0]:.1f}, {c['both']['ci95'][1]:.1f}]")
        if all(c == "-" for c in cols):
            continue
        label = "human pairs (their own first 400 ticks)" if name == "human pairs" else LABELS.get(name, name) + size_note(
            [cells[f"{la}/{name}"] for la in layouts if f"{la}/{name}" in cells])
        lines.append(f"| {label} | " + " | ".join(cols) + " |")
    for key in PAIRS:
        paired = data.get(key, {})
        cols = []
        for la in layouts:
            p = paired.get(la)
            cols.append("-" if not p else f"{p['mean']:+.1f} [{p['ci95'][0]:+.1f}, {p['ci95'][1]:+.1f}] p {p['p_value']:.3f}")
        if any(c != "-" for c in cols):
            lines.append(f"| **{PAIR_LABELS[key]}** (paired) | " + " | ".join(cols) + " |")
    table = "\n".join(lines) + "\n\n" + training_table(layouts, Path(args.policies), Path(args.cpu))
    Path(args.table).parent.mkdir(parents=True, exist_ok=True)
    Path(args.table).write_text(table)
    page = Path(args.page)
    if page.exists() and BEGIN in page.read_text():
        text = page.read_text()
        head, rest = text.split(BEGIN, 1)
        page.write_text(head + BEGIN + "\n" + table + END + rest.split(END, 1)[1])
        print(f"updated the table in {page}")
    print(table)
    chart(data, layouts, Path(args.img))
    return 0


def size_note(row: list[dict[str, Any]]) -> str:
    """`` (n S seeds x G games)`` for a row evaluated at another size than :data:`FULL` ('' else)."""
    sizes = sorted({(len(c["seeds"]), c["games_per_seed"]) for c in row if "games_per_seed" in c})
    if not sizes or sizes == [FULL]:
        return ""
    return " (n " + "; ".join(f"{s} seeds x {g} games" for s, g in sizes) + ")"


def cpu_minutes(path: Path) -> dict[str, float]:
    """Training run name -> CPU minutes (user + sys) from ``path`` (see :data:`CPU`); {} if absent."""
    if not path.exists():
        return {}
    out = {}
    for line in path.read_text().splitlines():
        parts = line.split("\t")
        if len(parts) == 4:
            out[parts[0]] = (float(parts[1]) + float(parts[2])) / 60
    return out


def training_table(layouts: list[str], policies: Path, cpu_path: Path = CPU) -> str:
    """Per shipped policy: its training budget as spent (updates, kitchen-steps, minutes, CPU
    minutes where measured, the shaped-reward weight at the end) and its return with its own
    training partner. A stage-2 policy's figures are its own stage's (stage 1 is the ``_sp`` row)."""
    cpu = cpu_minutes(cpu_path)
    lines = ["| policy | partner | starts from | updates | kitchen-steps | wall (min) | CPU (min) | steps/s "
             "| shaped weight at end | sparse with training partner (mean ± 95% half-width, n games) |",
             "|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for la in layouts:
        for suffix, run_name in PPO_AGENTS.values():
            meta_path = policies / f"{la}_{suffix}" / "meta.json"
            if not meta_path.exists():
                continue
            m = json.loads(meta_path.read_text())
            c = m["config"]
            weight = max(0.0, c["shaped_coef"] * (1 - m["env_steps"] / c["shaping_horizon"]))
            ev = m.get("evaluation") or {}
            minutes = cpu.get(run_name.format(la))
            lines.append(f"| `{la}_{suffix}` | {m['partner']} | {c.get('init_policy') or 'scratch'} | {m['updates']} | "
                         f"{m['env_steps'] / 1e6:.2f}M | {m['wall_s'] / 60:.1f} | "
                         f"{'-' if minutes is None else f'{minutes:.1f}'} | {m['env_steps'] / m['wall_s']:,.0f} | {weight:.2f} | "
                         f"{ev.get('sparse_mean', float('nan')):.1f} ± {ev.get('sparse_ci95', float('nan')):.1f} "
                         f"({ev.get('episodes', 0)}) |")  # fmt: skip
    return "\n".join(lines) + "\n"


def chart(data: dict[str, Any], layouts: list[str], folder: Path) -> Path:
    """Figure 4's form: bars per layout, each agent + the proxy (both seats averaged, 95% intervals)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    cells = data["cells"]
    rows = [*AGENTS, "human pairs"]
    rows = [r for r in rows if any(f"{la}/{r}" in cells for la in layouts) and not r.endswith("_seed1")]
    colours = {"PPO_BC_SPinit": "tab:blue", "PPO_SP_long": "tab:orange", "PPO_SP": "navajowhite",
               "PPO_BC": "lightsteelblue", "BC": "tab:green", "GA": "tab:purple", "stay": "lightgrey",
               "random": "darkgrey", "MonTA": "lightcoral", "MonTA_check": "tab:red", "MonTA_oracle_bc": "darkred",
               "SAA": "tab:cyan", "PPO_BC_30min": "navy", "human pairs": "black"}  # fmt: skip
    width = 0.8 / len(rows)
    fig, ax = plt.subplots(figsize=(11, 4.6))
    for j, name in enumerate(rows):
        xs, ys, lo, hi = [], [], [], []
        for i, la in enumerate(layouts):
            c = cells.get(f"{la}/{name}")
            if c:
                xs.append(i + (j - (len(rows) - 1) / 2) * width)
                ys.append(c["both"]["mean"])
                lo.append(c["both"]["mean"] - c["both"]["ci95"][0])
                hi.append(c["both"]["ci95"][1] - c["both"]["mean"])
        label = f"{LABELS.get(name, name)} + H_proxy" if name != "human pairs" else "human pairs (own, first 400 ticks)"
        ax.bar(xs, ys, width, yerr=[lo, hi], capsize=2, color=colours[name], label=label,
               hatch="//" if name == "human pairs" else None, edgecolor="white" if name == "human pairs" else None)  # fmt: skip
    ax.set_xticks(np.arange(len(layouts)), [SHORT[la] for la in layouts])
    ax.set_ylabel("sparse reward per 400-tick game")
    ax.set_title("Agents with the held-out human proxy, both seats averaged (95% intervals over seeds)", fontsize=10)
    fig.legend(*ax.get_legend_handles_labels(), fontsize=7, ncol=4, loc="lower center", frameon=False)
    fig.tight_layout(rect=(0, 0.14, 1, 1))  # the legend sits below the axes, covering no bar
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "carroll_fig4.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")
    return path


def curves(args: argparse.Namespace) -> int:
    """Every snapshot of the runs, and the final policy, beside the proxy (``--games`` games of one
    seed, half in each seat; interval over the games), then a PNG per layout."""
    from baselines.ppo.proxy_eval import play_with_proxy, summarise
    from baselines.ppo.train import SNAPSHOTS

    out = Path(args.json_curves)
    data = _read(out)
    todo = []
    for la in args.layouts:
        for kind, run_name in STAGES.items():
            run = Path(args.runs) / run_name.format(la)
            folders = [*sorted((run / SNAPSHOTS).glob("update_*")), *([run] if (run / "curve.png").exists() else [])]
            for snap in folders:
                key = f"{la}/{kind}/{'final' if snap == run else snap.name}"
                if data.get(key, {}).get("games_per_seed") != args.games:
                    todo.append((la, kind, snap, key))
    progress = Progress.on_stderr(len(todo) * 400, unit="ticks")
    for la, kind, snap, key in todo:
        meta = json.loads((snap / "meta.json").read_text())
        tag = f"{SHORT[la]} {kind} {key.rsplit('/', 1)[1]}"
        result = play_with_proxy(f"ppo:{snap}", la, 100, args.games, on_tick=lambda tag=tag: progress.update(1, postfix=tag))
        data[key] = {"layout": la, "kind": kind, "update": meta["updates"], "env_steps": meta["env_steps"],
                     "wall_s": meta["wall_s"], "games_per_seed": args.games,
                     "proxy": summarise(result.scores).to_dict()}  # fmt: skip
        _write(out, data)
    progress.close()
    for la in args.layouts:
        plot_curves(la, data, Path(args.runs), Path(args.img))
    return 0


STAGES = {"sp": "ppo_sp_{}", "bc": "ppo_bc_{}", "sp_long": "ppo_stage2_sp_{}", "bc_spinit": "ppo_stage2_bc_{}",
          "bc_30min": "ppo_stage2_bc_{}_30min"}  # fmt: skip
"""Curve kind -> training run folder; the stage-2 runs start where stage 1's ``sp`` run ended."""
CURVE_STYLE = {
    "sp": ("tab:orange", "PPO_SP stage 1"), "bc": ("lightsteelblue", "PPO_BC from scratch (previous run)"),
    "sp_long": ("saddlebrown", "PPO_SP trained on"), "bc_spinit": ("tab:blue", "PPO_BC (SP-initialised)"),
    "bc_30min": ("navy", "PPO_BC (SP-init), stage 2 x3 (30-min budget)"),
}  # fmt: skip
STAGE2 = ("sp_long", "bc_spinit", "bc_30min")
"""The curve kinds that start where stage 1's self-play run ended."""


def plot_curves(layout: str, data: dict[str, Any], runs: Path, folder: Path) -> Path | None:
    """Sparse return per game against wall time and kitchen-steps: the training partner's (from the
    training log) and the human proxy's (the snapshots), for every run; a stage-2 run is drawn from
    where stage 1's self-play run ended (its steps and minutes count)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from baselines.ppo.train import read_curve

    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    drawn = False
    def read_log(kind: str) -> list[dict[str, Any]]:  # the run's log, else the shipped policy's copy
        return read_curve(runs / STAGES[kind].format(layout)) or read_curve(SHIPPED / f"{layout}_{kind}")

    stage1 = read_log("sp")
    start = {"env_steps": stage1[-1]["env_steps"], "wall_s": stage1[-1]["wall_s"]} if stage1 else None
    for kind in STAGES:
        colour, name = CURVE_STYLE[kind]
        offset = start if kind in STAGE2 else {"env_steps": 0, "wall_s": 0.0}
        if offset is None:
            continue
        log = [r for r in read_log(kind) if r.get("sparse_mean") is not None]
        snaps = sorted((v for v in data.values() if v.get("layout") == layout and v.get("kind") == kind),
                       key=lambda v: v["update"])  # fmt: skip
        who = "self-play" if kind.startswith("sp") else "BC partner"
        for ax, x_key, scale in ((axes[0], "env_steps", 1e6), (axes[1], "wall_s", 60)):
            if log:
                drawn = True
                ax.plot([(r[x_key] + offset[x_key]) / scale for r in log], [r["sparse_mean"] for r in log],
                        color=colour, lw=0.8, alpha=0.6, label=f"{name} with its training partner ({who})")  # fmt: skip
            if snaps:
                ax.errorbar([(v[x_key] + offset[x_key]) / scale for v in snaps], [v["proxy"]["mean"] for v in snaps],
                            yerr=[[v["proxy"]["mean"] - v["proxy"]["ci95"][0] for v in snaps],
                                  [v["proxy"]["ci95"][1] - v["proxy"]["mean"] for v in snaps]],
                            color=colour, marker="o", ls="--", capsize=2, label=f"{name} + human proxy")  # fmt: skip
    if not drawn:
        plt.close(fig)
        return None
    axes[0].set_xlabel("kitchen-steps (millions)")
    axes[1].set_xlabel("wall time (minutes, one core, shared machine)")
    axes[0].set_ylabel("sparse reward per 400-tick game")
    axes[0].set_ylim(bottom=0)
    axes[1].legend(fontsize=7, loc="upper left", frameon=False)
    fig.suptitle(f"{layout}: learning curves (stage 2 from the end of stage 1's self-play run)", fontsize=10)
    fig.tight_layout()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"carroll_curve_{layout}.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--layouts", nargs="+", default=list(LAYOUTS), choices=LAYOUTS, metavar="LAYOUT")
    common.add_argument("--json", default=str(RESULTS), help=f"results file (default {RESULTS})")
    common.add_argument("--img", default="docs/results/img", help="folder of the PNGs")
    common.add_argument("--table", default="runs/carroll_table.md", help="the markdown table (also printed)")
    common.add_argument("--page", default="docs/results/carroll.md", help="the page whose table is replaced")
    common.add_argument("--policies", default=str(SHIPPED), help="folder of the <layout>_sp / <layout>_bc policies")
    common.add_argument("--threads", type=int, default=1, help="torch threads (1 is fastest on a shared CPU)")
    common.add_argument("--cpu", default=str(CPU), help="CPU time per training run (TSV from /usr/bin/time)")
    ev = sub.add_parser("evaluate", parents=[common], help="every agent + the human proxy, both seats")
    ev.add_argument("--agents", nargs="+", default=[a for a in AGENTS if a not in OWN_RUNS], choices=AGENTS,
                    metavar="AGENT", help="default: all but the seed-1 and 30-min runs (those: --policies runs) and "
                    "the model and planner rows sized apart (SAA, MonTA_check, MonTA_oracle_bc)")  # fmt: skip
    ev.add_argument("--seeds", type=int, default=10)
    ev.add_argument("--games", type=int, default=8, help="games per seed, half in each seat (even)")
    cu = sub.add_parser("curves", parents=[common], help="the runs' snapshots + the human proxy, and the PNGs")
    cu.add_argument("--runs", default="runs", help="folder of the training runs (ppo_{sp,bc}_<layout>, ppo_stage2_...)")
    cu.add_argument("--games", type=int, default=8)
    cu.add_argument("--json-curves", default=str(CURVES))
    sub.add_parser("report", parents=[common], help="table, CSV and bar chart from the results JSON")
    args = parser.parse_args(argv)
    if getattr(args, "games", 2) % 2 or getattr(args, "games", 2) < 2:
        parser.error(f"--games: {args.games}: an even number >= 2 (half the games in each seat)")
    import torch
    from threadpoolctl import threadpool_limits

    torch.set_num_threads(args.threads)
    try:
        with threadpool_limits(args.threads, user_api="blas"):  # numpy's BLAS too (the BC models)
            return {"evaluate": evaluate, "curves": curves, "report": report}[args.command](args)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
