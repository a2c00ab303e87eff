#!/usr/bin/env bash
# The evaluation half of stage 2 (docs/results/carroll.md), niced beside the training: each layout's
# "PPO_SP (trained on)" and "PPO_BC (SP-initialised)" as soon as both have finished (copied, small,
# into baselines/ppo/checkpoints/<layout>_{sp_long,bc_spinit}) + the human proxy, then their
# snapshots' learning curves; finally the report (with the CPU times of runs/carroll_logs/stage2_cpu.tsv).
#   bash scripts/carroll_stage2_evaluate.sh [GAMES_PER_SEED]   (default 16)
set -u
games=${1:-16}
layouts=(cramped_room asymmetric_advantages coordination_ring forced_coordination counter_circuit_o_1order)
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
run() { nice -n 10 python scripts/carroll_reproduction.py "$@"; }
for layout in "${layouts[@]}"; do
  until [ -e "runs/ppo_stage2_sp_${layout}/curve.png" ] && [ -e "runs/ppo_stage2_bc_${layout}/curve.png" ]; do sleep 20; done
  for pair in sp:sp_long bc:bc_spinit; do
    dest="baselines/ppo/checkpoints/${layout}_${pair#*:}"
    mkdir -p "$dest"
    cp "runs/ppo_stage2_${pair%%:*}_${layout}/"{policy.pt,meta.json,curve.jsonl} "$dest/"
  done
  run evaluate --layouts "$layout" --agents PPO_SP_long PPO_BC_SPinit --seeds 10 --games "$games"
  run curves --layouts "$layout" --games 8
done
cp runs/carroll_logs/stage2_cpu.tsv docs/results/carroll_cpu.tsv
run report
echo "$(date -u +%H:%M:%S) evaluation done"
