name: ml_train_d_020
grid: |
  XXXXSDX
  XXXX  X
  XO  X X
  XXX 2 X
  XXX  1P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 27.27%'
