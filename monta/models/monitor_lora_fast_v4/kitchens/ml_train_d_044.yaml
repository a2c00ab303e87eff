name: ml_train_d_044
grid: |
  XXOXXXX
  X  PXXX
  X D2SXX
  P   XXX
  X 1XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
