# The free-text adapters on a GPU, for a larger base (any Hugging Face id); runs unchanged where a
# GPU exists (device auto picks cuda, dtype auto bf16), and on a CPU only very slowly. Set task:
# path_adapter (and out) for the path adapter. Same data and held-out test split as the CPU configs.
#   overcooked-pz train-monitor configs/adapter_lora_free_gpu.yaml
out: runs/subtask_adapter_free_gpu
task: subtask_adapter
protocol: free_text
base_model: Qwen/Qwen2.5-0.5B-Instruct
seed: 0
data:
  frames: runs/adapter_frames
  heldout: configs/modules_smollm2.yaml
lora:
  r: 16
  alpha: 32
  dropout: 0.05
train:
  epochs: 4
  batch_size: 8
  lr: 5.0e-4
  warmup_steps: 20
  save_every: 50
runtime:
  device: auto
  dtype: auto
  threads: null
