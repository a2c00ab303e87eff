name: ml_train_d_047
grid: |
  XDXSOXX
  X    XX
  X1X2  X
  XXX X X
  XXP XXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 18.18%'
