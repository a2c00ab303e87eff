# The v4 subtask adapter (configs/adapter_lora_subtask_free_v4_cpu.yaml) on twice the examples, one
# epoch: max_train 192 instead of 96 (the same data files, the same 48 steps of batch 4), so the shorter
# prompt gets the examples v3's recipe left unused. Picked by val, held out once
# (configs/modules_fresh_llm_fast.yaml).
#   nice -n 10 taskset -c 0 overcooked-pz train-monitor configs/adapter_lora_subtask_free_v4_192_cpu.yaml
out: runs/subtask_adapter_free_v4_192_cpu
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
  max_train: 192
  max_val: 24
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: 8
train:
  epochs: 1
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
