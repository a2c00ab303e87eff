# The LoRA monitor trained long on one CPU core, as a background job (issue 30), on kitchens no
# evaluation uses:
# - 200 TRAINING kitchens and 16 VALIDATION kitchens drawn by the generator from the seeds below
#   (monta.training.kitchens, the one draw: harness.fresh.draw_kitchens), each refused if it is a
#   twin (up to mirroring) of a shipped kitchen (every benchmark kitchen, monta_18/24 included) or
#   of another drawn one; every adapter the run writes ships them (kitchens/ and provenance.json),
#   so evaluate-modules refuses an evaluation kitchen that twins one of them;
# - 7,000 oracle-labelled training frames on them, 1,000 a class kept (none / subtask / path,
#   balanced: 3,000 examples an epoch); validation 40 a class (n = 120) on the validation kitchens,
#   a learning-curve point every 25 steps (200 examples) with the adapter kept (OUT/curve/step_N);
# - no test split here: the headline is configs/modules_fresh_lora.yaml, frames of 12 kitchens
#   generated at evaluation time (seeds 31001/31002), never seen in training or selection.
# Prompt lora_monitor_v3 (the static rules a cached prefix, then the decisive relations: the clash,
# the two goals, same target / kind, held items, pots). Checkpointed every 10 steps: rerun to resume.
#   nohup nice -n 19 overcooked-pz train-monitor configs/monitor_lora_long_cpu.yaml > runs/monitor_lora_long_cpu.log 2>&1 &
#   python scripts/monitor_curve.py runs/monitor_lora_long_cpu
# The same recipe on a GPU: configs/monitor_lora_long_gpu.yaml.
out: runs/monitor_lora_long_cpu
task: monitor
base_model: smollm2-135m
seed: 0
data:
  generate:
    seed: 5
    n: {train: 7000, val: 840}
    kitchens:
      train:
        - {seed: 76001, count: 50, fluency: "0:0.5", size: [9, 7], prefix: ml_train_a}
        - {seed: 76002, count: 50, fluency: "0:0.5", size: [8, 6], prefix: ml_train_b}
        - {seed: 76003, count: 50, fluency: "0:0.5", size: [10, 7], prefix: ml_train_c}
        - {seed: 76004, count: 50, fluency: "0:0.5", size: [7, 6], prefix: ml_train_d}
      val:
        - {seed: 77001, count: 8, fluency: "0:0.5", size: [9, 7], prefix: ml_val_a}
        - {seed: 77002, count: 8, fluency: "0:0.5", size: [8, 6], prefix: ml_val_b}
  train_per_class: 1000
  val_per_class: 40
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: null                  # every layer
train:
  epochs: 2
  batch_size: 8
  lr: 5.0e-4
  warmup_steps: 20
  save_every: 10
  eval_every: 25
  keep_curve: true
  test_after: false
runtime:
  device: auto
  dtype: auto                   # fp32 on this AVX2 CPU (bf16 matmuls are emulated there)
  threads: 1
