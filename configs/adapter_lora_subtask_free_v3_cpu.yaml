# LoRA-tune SmolLM2-135M as the SUBTASK adapter in the free-text protocol with the latency prompt
# free_subtask_adapter_v3 (the kitchen in a KV-cached prefix, the conflict and both agents' goals
# and distances first, answers " you: pickup tomato 3,6"), on a CPU with one torch thread.
# ~20 min of CPU on one free core (about an hour at a third of a core, load 5-7):
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_subtask_free_v3_cpu.yaml
# Data: 900 frames generated on TRAINING kitchens only (the low-fluency kitchens minus the held-out
# monta_18/24 and the overall evaluation's monta_19/27), split by layout (75% train, 25% val);
# frames near-duplicating any frame of configs/modules_smollm2.yaml are never drawn. The evaluation
# frames (configs/modules_fresh_llm.yaml: kitchens generated at evaluation time and refused if they
# twin a kitchen the adapter learned from; configs/modules_human_llm.yaml: the classic kitchens of
# the 2019 human games) are on other kitchens by construction.
out: runs/subtask_adapter_free_v3_cpu
task: subtask_adapter
protocol: free_text
prompt: free_subtask_adapter_v3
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
