# The free-text PATH adapter trained to generalise to kitchens it never saw (issue 30), on a CPU (1 thread):
# - 200 TRAINING kitchens and 16 VALIDATION kitchens drawn by the generator from the seeds below (few
#   frames each), none a twin (up to mirroring) of a shipped kitchen (the held-out monta_18/24 included)
#   or of each other; the adapter ships them with its provenance, so the held-out guard refuses them;
# - the kitchen-relative prompt free_path_adapter_v4 (maps centred on each agent, answers as a move from
#   the agent's cell: " human 1 left 1 up"), so no absolute cell is learnable;
# - every answer the oracle rates as good as its own counts as right in the loss (train.equal_targets);
# - a small LoRA (r 8, top 8 layers), lr 3e-4, one epoch, a val point (and the adapter kept) every 25 steps, 200 steps.
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_path_free_kitchens_cpu.yaml
#   python scripts/adapter_curve.py runs/path_adapter_free_kitchens_cpu --n-fresh 400 --fresh-seed 7 --max-frames 150
# Checkpointed every 10 steps: rerun the same command to resume after a kill.
out: runs/path_adapter_free_kitchens_cpu
task: path_adapter
protocol: free_text
prompt: free_path_adapter_v4
base_model: smollm2-135m
seed: 0
data:
  generate:
    seed: 3
    n: {train: 3500, val: 420}
    kitchens:
      train:
        - {seed: 71001, count: 50, fluency: "0:0.5", size: [6, 6], prefix: pa_train_a}
        - {seed: 71002, count: 50, fluency: "0:0.5", size: [7, 6], prefix: pa_train_b}
        - {seed: 71003, count: 50, fluency: "0:0.5", size: [8, 7], prefix: pa_train_c}
        - {seed: 71004, count: 50, fluency: "0:0.5", size: [9, 6], prefix: pa_train_d}
      val:
        - {seed: 72001, count: 8, fluency: "0:0.5", size: [6, 6], prefix: pa_val_a}
        - {seed: 72002, count: 8, fluency: "0:0.5", size: [8, 7], prefix: pa_val_b}
  heldout: configs/modules_smollm2.yaml
  max_val: 60
lora:
  r: 8
  alpha: 16
  dropout: 0.05
  layers: 8
train:
  epochs: 1
  batch_size: 4
  lr: 3.0e-4
  warmup_steps: 10
  max_steps: 200               # 800 examples: the LR decays to zero there
  save_every: 10
  eval_every: 25
  keep_curve: true
  max_options: 8
  equal_targets: true
  test_after: false
runtime:
  device: auto
  dtype: auto                  # fp32 on this AVX2 CPU: bf16 matmuls are emulated there, ~40x slower
  threads: 1
