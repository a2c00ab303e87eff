name: ml_train_c_049
grid: |
  XXXXXXXXXX
  X1  OXPXXX
  X X X  XXX
  S 2    XXX
  D  X X XXX
  XX  XX XXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 45.00%'
