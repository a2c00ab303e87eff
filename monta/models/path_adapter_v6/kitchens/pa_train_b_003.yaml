name: pa_train_b_003
grid: |
  XXXXXXX
  X   1 O
  XX XX2D
  XXXX  S
  XXXXP X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 40.00%'
