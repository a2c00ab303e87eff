#!/usr/bin/env bash
# Train the ten agents of the Carroll et al. 2019 reproduction (docs/results/carroll.md), one at a
# time on one core: PPO_SP then PPO_BC per layout, each from its config (configs/ppo_{sp,bc}_<layout>.yaml).
# A finished run (its curve.png written) is skipped; an interrupted one resumes from its checkpoint.
#   bash scripts/carroll_train.sh [LAYOUT ...]   (logs in runs/carroll_logs/)
set -u
layouts=("$@")
if [ ${#layouts[@]} -eq 0 ]; then
  layouts=(cramped_room asymmetric_advantages coordination_ring forced_coordination counter_circuit_o_1order)
fi
mkdir -p runs/carroll_logs
for layout in "${layouts[@]}"; do
  for kind in sp bc; do
    if [ -e "runs/ppo_${kind}_${layout}/curve.png" ]; then
      echo "$(date -u +%H:%M:%S) skip ppo_${kind}_${layout} (finished)"
      continue
    fi
    echo "$(date -u +%H:%M:%S) train ppo_${kind}_${layout}"
    overcooked-pz train-ppo "configs/ppo_${kind}_${layout}.yaml" > "runs/carroll_logs/ppo_${kind}_${layout}.log" 2>&1 \
      || echo "$(date -u +%H:%M:%S) FAILED ppo_${kind}_${layout} (see runs/carroll_logs/ppo_${kind}_${layout}.log)"
  done
done
echo "$(date -u +%H:%M:%S) done"
