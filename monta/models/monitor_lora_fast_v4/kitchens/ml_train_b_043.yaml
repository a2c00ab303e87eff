name: ml_train_b_043
grid: |
  XXXXXXXX
  XXD 2  X
  XXX X PX
  X   X XX
  XOXXS 1X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 16.67%'
