#!/usr/bin/env bash
# The rows of docs/results/carroll.md sized to the CPU apart from the 10 x 16 games of the PPO rows: MonTA-check,
# MonTA-oracle with the BC model as its partner model, and SAA, each + the human proxy in both seats (one game per
# seat per evaluation seed; seeds 0..S-1, the same first seeds as every other row), one after the other, niced.
# Each finished (layout, agent) cell is kept in docs/results/carroll.json; a rerun skips it.
#   bash scripts/carroll_agents_evaluate.sh                       # sizes below
#   CHECK_SEEDS=10 ORACLE_SEEDS=10 SAA_SEEDS=3 bash scripts/carroll_agents_evaluate.sh
set -u
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
run() { nice -n "${NICE:-10}" python scripts/carroll_reproduction.py "$@"; }
run evaluate --agents MonTA_check --seeds "${CHECK_SEEDS:-10}" --games 2
run evaluate --agents MonTA_oracle_bc --seeds "${ORACLE_SEEDS:-10}" --games 2
run evaluate --agents SAA --seeds "${SAA_SEEDS:-3}" --games 2
echo "$(date -u +%H:%M:%S) evaluation done"
