name: ml_train_d_043
grid: |
  XXXXXXX
  X     X
  X1X X X
  P  X  S
  O 2PDXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 21.43%'
