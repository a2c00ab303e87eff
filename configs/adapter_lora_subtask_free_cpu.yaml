# LoRA-tune SmolLM2-135M as the SUBTASK adapter in the free-text protocol, on a CPU (1 thread):
# no option list; every well-formed answer (" you: pickup dish", " human: ...") is scored as a
# continuation (constrained decoding, monta/prompts/free_text.py) and trained with cross-entropy over the
# target and up to 7 sampled alternatives (a ranking loss). ~20 min on 2 shared cores (load 10).
#   overcooked-pz scenarios generate --n 700 --seed 0 --split 0.75:0.25:0 --out runs/adapter_frames \
#     --layouts monta_15 monta_17 monta_20 monta_21 monta_22 monta_23 monta_25 monta_26
#   overcooked-pz train-monitor configs/adapter_lora_subtask_free_cpu.yaml
# Data: frames on TRAINING layouts only (the low-fluency kitchens minus the held-out monta_18/24
# and the overall-evaluation monta_19/27; val = 2 of them, by layout), checked against every frame
# of configs/modules_smollm2.yaml (near keys); that config's held-out frames are the test split.
out: runs/subtask_adapter_free_cpu
task: subtask_adapter
protocol: free_text
base_model: smollm2-135m
seed: 0
data:
  frames: runs/adapter_frames
  heldout: configs/modules_smollm2.yaml
  max_train: 64
  max_val: 16
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: 8
train:
  epochs: 2
  batch_size: 4
  lr: 1.0e-3
  warmup_steps: 6
  save_every: 10
  max_options: 8
  test_after: false
runtime:
  device: auto
  dtype: auto
  threads: 1
