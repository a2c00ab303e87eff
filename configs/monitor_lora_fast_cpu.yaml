# The fast LoRA monitor (issue 30: >= 90% at >= 7 Hz on one CPU core): SmolLM2-135M cut to its
# first 10 decoder layers (base_layers; the embeddings, final norm and head kept) with the compact
# prompt lora_monitor_v4 (v3's cached rules, then the same relations in ~36 tokens instead of 86).
# A call costs ~0.115 s of CPU on this AVX2 core (8.7 Hz; python -m benchmarks monitor_depth),
# against 0.46 s for the full model with v3.
# Data: exactly configs/monitor_lora_long_cpu.yaml's (200 generated training kitchens, 16
# validation kitchens, none a twin of a shipped one; 1,000 examples a class, val 40 a class), 250
# steps of 8 (2,000 examples, two thirds of an epoch; the rate decays to 0 at step 250), a val point
# every 25 steps with the adapter kept; the step is picked on val only. The long run's frames can be reused as they are (its generate.json matches):
#   mkdir -p runs/monitor_lora_fast_cpu && cp -r runs/monitor_lora_long_cpu/data runs/monitor_lora_fast_cpu/
#   nohup nice -n 10 overcooked-pz train-monitor configs/monitor_lora_fast_cpu.yaml > runs/monitor_lora_fast_cpu.log 2>&1 &
#   python scripts/monitor_curve.py runs/monitor_lora_fast_cpu
# Headline: overcooked-pz evaluate-modules configs/modules_fresh_lora_fast.yaml. GPU twin:
# configs/monitor_lora_fast_gpu.yaml. Checkpointed every 10 steps: rerun to resume.
out: runs/monitor_lora_fast_cpu
task: monitor
prompt: lora_monitor_v4
base_model: smollm2-135m
base_layers: 10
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
  layers: null                  # every kept layer
train:
  epochs: 1
  max_steps: 250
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
