name: pa_train_d_003
grid: |
  XXXPXXXXX
  XXX     X
  XX X X XX
  X2 1 X  X
  XX X  S X
  XXDXOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 27.78%'
