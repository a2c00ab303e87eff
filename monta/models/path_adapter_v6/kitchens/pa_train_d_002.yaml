name: pa_train_d_002
grid: |
  XXXSDXXXX
  X2O 1X  X
  X  X  X X
  XX      X
  XXX X X P
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 26.32%'
