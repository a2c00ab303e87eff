name: pa_train_d_048
grid: |
  XXXPXXXXX
  X       X
  X X1 XX O
  X  X X XX
  X DX2   X
  XXXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
