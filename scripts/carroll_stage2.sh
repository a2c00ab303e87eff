#!/usr/bin/env bash
# Stage 2 of the Carroll et al. reproduction (docs/results/carroll.md): from each layout's shipped
# self-play policy, PPO_SP trains on in self-play and "PPO_BC (SP-initialised)" beside the BC model,
# the same kitchen-steps each (configs/ppo_stage2_{sp,bc}_<layout>.yaml), one run at a time, niced.
# Each run's CPU time (user + sys, one core) goes to runs/carroll_logs/stage2_cpu.tsv.
# A finished run (its curve.png written) is skipped; an interrupted one resumes from its checkpoint.
#   bash scripts/carroll_stage2.sh [sp|bc|both] [LAYOUT ...]
#   SEED=1 bash scripts/carroll_stage2.sh both coordination_ring   # another training seed (out ..._seed1)
#   VARIANT=_30min NICE=10 bash scripts/carroll_stage2.sh bc coordination_ring forced_coordination
#       # configs/ppo_stage2_bc_<layout>_30min.yaml: stage 2 to its plateau inside the 30-minute budget
set -u
kinds=${1:-both}; shift || true
[ "$kinds" = both ] && kinds="sp bc"
layouts=("$@")
if [ ${#layouts[@]} -eq 0 ]; then
  layouts=(cramped_room asymmetric_advantages coordination_ring forced_coordination counter_circuit_o_1order)
fi
mkdir -p runs/carroll_logs
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1   # numpy BLAS on one thread (benchmarks/bc_partner.py)
for kind in $kinds; do
  for layout in "${layouts[@]}"; do
    config="configs/ppo_stage2_${kind}_${layout}${VARIANT:-}.yaml"
    name="ppo_stage2_${kind}_${layout}${VARIANT:-}${SEED:+_seed${SEED}}"
    if [ -e "runs/${name}/curve.png" ]; then echo "$(date -u +%H:%M:%S) skip ${name} (finished)"; continue; fi
    echo "$(date -u +%H:%M:%S) train ${name}"
    /usr/bin/time -f "${name}\t%U\t%S\t%e" -a -o runs/carroll_logs/stage2_cpu.tsv \
      nice -n "${NICE:-5}" overcooked-pz train-ppo "$config" ${SEED:+--seed "$SEED" --out "runs/${name}"} \
      > "runs/carroll_logs/${name}.log" 2>&1 \
      || echo "$(date -u +%H:%M:%S) FAILED ${name} (see runs/carroll_logs/${name}.log)"
  done
done
echo "$(date -u +%H:%M:%S) done"
