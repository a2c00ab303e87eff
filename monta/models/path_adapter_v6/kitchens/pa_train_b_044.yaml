name: pa_train_b_044
grid: |
  XXXXXXX
  XX2 SXX
  X   XXX
  XO X XX
  D  1  X
  XPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 41.67%'
