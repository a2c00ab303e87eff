name: pa_train_b_024
grid: |
  XXXXXDX
  X X   X
  X   XXX
  P O  1X
  X  2S X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 40.00%'
