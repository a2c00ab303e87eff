name: pa_train_d_020
grid: |
  XPXXXXXXX
  X2      X
  X X S X X
  XX   X  X
  XXX  XO1X
  XXXXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 36.84%'
