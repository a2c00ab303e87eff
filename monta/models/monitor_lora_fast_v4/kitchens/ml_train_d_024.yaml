name: ml_train_d_024
grid: |
  XXXXXXX
  O    2X
  XX SX X
  XD1 XXX
  XXXPXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 11.11%'
