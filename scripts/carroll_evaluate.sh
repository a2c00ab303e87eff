#!/usr/bin/env bash
# The evaluation half of the Carroll et al. reproduction (docs/results/carroll.md), niced beside
# the training: first the agents that need no training (BC, GA, stay, random + the proxy) on every
# layout, then each layout's PPO_SP and PPO_BC as soon as both have finished training (copied,
# small, into baselines/ppo/checkpoints/<layout>_{sp,bc}), and their snapshots' learning curves.
#   bash scripts/carroll_evaluate.sh [GAMES_PER_SEED]   (default 16)
set -u
games=${1:-16}
layouts=(cramped_room asymmetric_advantages coordination_ring forced_coordination counter_circuit_o_1order)
run() { nice -n 10 python scripts/carroll_reproduction.py "$@"; }
run evaluate --agents BC GA stay random --seeds 10 --games "$games"
for layout in "${layouts[@]}"; do
  until [ -e "runs/ppo_sp_${layout}/curve.png" ] && [ -e "runs/ppo_bc_${layout}/curve.png" ]; do sleep 20; done
  for kind in sp bc; do
    mkdir -p "baselines/ppo/checkpoints/${layout}_${kind}"
    cp "runs/ppo_${kind}_${layout}/"{policy.pt,meta.json,curve.jsonl} "baselines/ppo/checkpoints/${layout}_${kind}/"
  done
  run evaluate --layouts "$layout" --agents PPO_SP PPO_BC --seeds 10 --games "$games"
  run curves --layouts "$layout" --games 8
done
run report
echo "$(date -u +%H:%M:%S) evaluation done"
