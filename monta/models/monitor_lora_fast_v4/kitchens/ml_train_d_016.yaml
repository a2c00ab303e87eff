name: ml_train_d_016
grid: |
  XXXXXXX
  XXX1 XX
  O  P2 X
  XX    D
  XXXX PX
  XXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 18.18%'
