# Fine-tune SmolLM2-135M as the path adapter (System 2) on a CPU: pick the oracle's give-way plan
# among the candidates. Set task: subtask_adapter (and out) for the subtask adapter.
#   overcooked-pz train-monitor configs/adapter_lora_cpu.yaml
out: runs/path_adapter_lora_cpu
task: path_adapter
base_model: smollm2-135m
seed: 0
data:
  generate: {n: 1400, seed: 0}
  max_train: 200
  max_val: 30
  max_test: 40
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: null
train:
  epochs: 2
  batch_size: 4
  lr: 1.0e-3
  warmup_steps: 10
  save_every: 25
runtime:
  device: auto
  dtype: auto
  threads: 1
