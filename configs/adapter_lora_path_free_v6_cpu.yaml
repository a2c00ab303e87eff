# The path adapter on the relations alone (issue 30, latency): configs/adapter_lora_path_free_v5_cpu.yaml
# with the prompt free_path_adapter_v6 (v5 without its two maps: the clash and, per player, what it
# carries, its steps to goal, its nearest clearing wait and what giving way there costs) and 100
# steps; the same 194 training and 15 validation kitchens and the same frames (copy
# runs/path_adapter_free_v5_cpu/data to reuse them), picked by val SR_pa only.
#   mkdir -p runs/path_adapter_free_v6_cpu && cp -r runs/path_adapter_free_v5_cpu/data runs/path_adapter_free_v6_cpu/
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_path_free_v6_cpu.yaml
#   python scripts/adapter_curve.py runs/path_adapter_free_v6_cpu --n-fresh 400 --fresh-seed 7 --max-frames 150 --steps STEP
out: runs/path_adapter_free_v6_cpu
task: path_adapter
protocol: free_text
prompt: free_path_adapter_v6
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
  max_steps: 100               # 400 examples: the LR decays to zero there (v5 was flat from step 75)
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
