# configs/adapter_lora_path_free_kitchens_cpu.yaml with the v5 prompt (issue 30), on a CPU (1 thread):
# the same 194 generated training and 15 validation kitchens (seeds below; none a twin of a shipped
# kitchen, shipped with the adapter so the held-out guard refuses them), the same recipe and targets;
# only the prompt differs: free_path_adapter_v5 states the decisive relations first (per player what it
# carries, its steps to its goal, its nearest waiting cell that clears the other as a move from its
# cell, and the extra steps giving way there costs it; all from the project's planner, never the
# oracle's pick), then the two 5x5 maps. The answers are v4's (same cells, same 9.4% chance level).
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_path_free_v5_cpu.yaml
#   python scripts/adapter_curve.py runs/path_adapter_free_v5_cpu --n-fresh 400 --fresh-seed 7 --max-frames 150
# Checkpointed every 10 steps: rerun the same command to resume after a kill.
out: runs/path_adapter_free_v5_cpu
task: path_adapter
protocol: free_text
prompt: free_path_adapter_v5
base_model: smollm2-135m
seed: 0
data:
  generate:
    seed: 3
    n: {train: 3500, val: 420}
    kitchens:
      train:
        - {seed: 71001, count: 50, fluency: "0:0.5", size: [6, 6], prefix: pa_train_a}
        - {seed: 71002, count: 50, fluency: "0:0.5", size: [7, 6], prefix: pa_train_b}
        - {seed: 71003, count: 50, fluency: "0:0.5", size: [8, 7], prefix: pa_train_c}
        - {seed: 71004, count: 50, fluency: "0:0.5", size: [9, 6], prefix: pa_train_d}
      val:
        - {seed: 72001, count: 8, fluency: "0:0.5", size: [6, 6], prefix: pa_val_a}
        - {seed: 72002, count: 8, fluency: "0:0.5", size: [8, 7], prefix: pa_val_b}
  heldout: configs/modules_smollm2.yaml
  max_val: 60
lora:
  r: 8
  alpha: 16
  dropout: 0.05
  layers: 8
train:
  epochs: 1
  batch_size: 4
  lr: 3.0e-4
  warmup_steps: 10
  max_steps: 200               # 800 examples: the LR decays to zero there
  save_every: 10
  eval_every: 25
  keep_curve: true
  max_options: 8
  equal_targets: true
  test_after: false
runtime:
  device: auto
  dtype: auto                  # fp32 on this AVX2 CPU: bf16 matmuls are emulated there, ~40x slower
  threads: 1
