name: ml_train_c_005
grid: |
  XXXXXXXXXX
  X PX XXXXX
  X     XX X
  O  X X X X
  XX 2     X
  X  XX1XX S
  XXDXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 50.00%'
