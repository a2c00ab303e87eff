# The full recipe, for a GPU: every balanced train frame of a larger set, LoRA on all layers.
#   overcooked-pz train-monitor configs/monitor_lora_full.yaml
# Same prompt (lora_monitor_v3, prefix computed once per step) and the same layout groups as
# configs/monitor_lora_cpu.yaml: train kitchens only, best epoch on monta_20/26, test on the
# held-out monta_18/24. Swap base_model for a larger Hugging Face model (folder or id) if you
# have its weights. The recipe on generated kitchens only (no shipped kitchen in training or
# selection; headline on kitchens drawn at evaluation time) is configs/monitor_lora_long_gpu.yaml.
out: runs/monitor_lora_full
task: monitor
base_model: smollm2-135m
seed: 0
data:
  generate:
    n: {train: 6000, val: 600, test: 600}
    seed: 0
    jobs: 4
    layouts:
      train: [monta_15, monta_17, monta_21, monta_22, monta_23, monta_25]
      val: [monta_20, monta_26]
      test: [monta_18, monta_24]
  val_per_class: 100
  test_per_class: 150
  # teacher: {kind: openai, model: gpt-4o, base_url: ..., api_key_env: OPENAI_API_KEY}  # "-dist": learn a teacher's answers
lora:
  r: 32
  alpha: 64
  dropout: 0.05
  layers: null                  # every layer
train:
  epochs: 4
  batch_size: 16
  lr: 5.0e-4
  warmup_steps: 50
  save_every: 100
runtime:
  device: auto
  dtype: auto
  threads: null                 # leave torch's thread count alone
