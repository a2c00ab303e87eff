name: ml_train_c_020
grid: |
  XXXOXXXXXX
  XXX X XX X
  XXX12    X
  XXX X XX S
  XXX   X  D
  XP  X  X X
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 40.91%'
