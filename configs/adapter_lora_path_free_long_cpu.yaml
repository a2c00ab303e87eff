# The free-text PATH adapter trained long, as a background job on one CPU core: ~1,000 oracle-labelled
# path frames of the TRAINING kitchens (frames near-duplicating any evaluation frame of
# configs/modules_smollm2.yaml are never drawn), the short latency prompt free_path_adapter_v3, and
# the adapter kept at every learning-curve point (OUT/curve/step_N) so scripts/adapter_curve.py can
# measure the curve on held-out frames afterwards. Checkpointed every 10 steps: rerun the same
# command to resume after a kill.
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_path_free_long_cpu.yaml
#   python scripts/adapter_curve.py runs/path_adapter_free_long_cpu --n-fresh 600
# Layouts: the low-fluency kitchens minus the held-out monta_18/24 and the overall evaluation's
# monta_19/27, split by layout (75% train, 25% val). GPU variant: configs/adapter_lora_path_free_long_gpu.yaml.
out: runs/path_adapter_free_long_cpu
task: path_adapter
protocol: free_text
prompt: free_path_adapter_v3
base_model: smollm2-135m
seed: 0
data:
  generate:
    n: 4000
    seed: 1
    split: [0.75, 0.25, 0.0]
    layouts: [monta_15, monta_17, monta_20, monta_21, monta_22, monta_23, monta_25, monta_26]
  heldout: configs/modules_smollm2.yaml
  max_val: 40
lora:
  r: 16
  alpha: 32
  dropout: 0.05
  layers: 8
train:
  epochs: 2
  batch_size: 4
  lr: 5.0e-4
  warmup_steps: 20
  save_every: 10
  eval_every: 40                # a learning-curve point (val SR_pa, adapter kept) every 160 examples
  keep_curve: true
  max_options: 8
  test_after: false             # scripts/adapter_curve.py measures the kept adapters on held-out frames
runtime:
  device: auto
  dtype: auto
  threads: 1
