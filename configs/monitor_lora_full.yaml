# The full recipe, for a GPU: every balanced train frame of a 4000-frame set, LoRA on all layers.
#   overcooked-pz train-monitor configs/monitor_lora_full.yaml
# Swap base_model for a larger Hugging Face model (folder or id) if you have its weights.
out: runs/monitor_lora_full
task: monitor
base_model: smollm2-135m
seed: 0
data:
  generate: {n: 4000, seed: 0, jobs: 4}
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
