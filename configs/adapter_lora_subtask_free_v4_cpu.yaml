# LoRA-tune SmolLM2-135M as the SUBTASK adapter in the free-text protocol with the prompt
# free_subtask_adapter_v4: v3 in fewer tokens a call (the same cached kitchen prefix, the same relations
# in the same order and the same answers, the filler words dropped; docs/adapter-latency.md). The v3
# recipe (configs/adapter_lora_subtask_free_v3_cpu.yaml) with only the prompt changed: the same data
# (900 frames of TRAINING kitchens only, split by layout, near-duplicates of the evaluation frames of
# configs/modules_smollm2.yaml never drawn), the same LoRA and schedule; the adapter is picked by val.
#   nice -n 10 taskset -c 0 overcooked-pz train-monitor configs/adapter_lora_subtask_free_v4_cpu.yaml
out: runs/subtask_adapter_free_v4_cpu
task: subtask_adapter
protocol: free_text
prompt: free_subtask_adapter_v4
base_model: smollm2-135m
seed: 0
data:
  generate:
    n: 900
    seed: 2
    split: [0.75, 0.25, 0.0]
    layouts: [monta_15, monta_17, monta_20, monta_21, monta_22, monta_23, monta_25, monta_26]
  heldout: configs/modules_smollm2.yaml
  max_train: 96
  max_val: 24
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
