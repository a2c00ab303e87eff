name: pa_train_b_017
grid: |
  XXXXXXX
  X DX 1X
  X  2 XX
  XX X  S
  O   X P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 21.43%'
