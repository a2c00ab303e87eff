# The LoRA monitor trained long on one CPU core, as a background job: configs/monitor_lora_cpu.yaml
# with ten times the examples (300 a class: 900, balanced none/subtask/path, training kitchens
# only), a learning-curve point on the validation kitchens every 50 steps (300 examples) with the
# adapter kept there (OUT/curve/step_N), checkpointed every 10 steps (rerun to resume).
#   nice -n 10 overcooked-pz train-monitor configs/monitor_lora_long_cpu.yaml
# Layout groups as configs/monitor_lora_cpu.yaml: train on monta_15/17/21/22/23/25, pick the best
# epoch on monta_20/26, test once on the held-out monta_18/24. The GPU recipe is
# configs/monitor_lora_full.yaml.
out: runs/monitor_lora_long_cpu
task: monitor
base_model: smollm2-135m
seed: 0
data:
  generate:
    n: {train: 2400, val: 300, test: 300}
    seed: 0
    layouts:
      train: [monta_15, monta_17, monta_21, monta_22, monta_23, monta_25]
      val: [monta_20, monta_26]
      test: [monta_18, monta_24]
  train_per_class: 300
  val_per_class: 20
  test_per_class: 50
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: null
train:
  epochs: 2
  batch_size: 6
  lr: 1.0e-3
  warmup_steps: 10
  save_every: 10
  eval_every: 50
  keep_curve: true
runtime:
  device: auto
  dtype: auto
  threads: 1
