name: pa_train_d_049
grid: |
  XOXXXXXXX
  X   XXXXX
  X XX2XX X
  X  D 1P S
  XX      X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 23.53%'
