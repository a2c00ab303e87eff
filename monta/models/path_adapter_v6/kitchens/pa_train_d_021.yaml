name: pa_train_d_021
grid: |
  XXPXXXPDX
  X    2  O
  X  X X XX
  X1X    SX
  X  X X  X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 47.62%'
