name: pa_train_b_049
grid: |
  XXXXXXX
  X 1 X S
  XX X  P
  X   2 X
  X  X  X
  XXDXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 43.75%'
