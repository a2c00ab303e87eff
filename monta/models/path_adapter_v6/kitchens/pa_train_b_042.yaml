name: pa_train_b_042
grid: |
  XXXXXXX
  XX  X S
  XXX   X
  XX  1 X
  XX   2X
  XXXODPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 50.00%'
