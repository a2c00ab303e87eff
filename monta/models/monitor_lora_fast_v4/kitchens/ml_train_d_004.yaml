name: ml_train_d_004
grid: |
  XXXXSXX
  P XX 2X
  O  1 XX
  X  XXXX
  XXDXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
