name: ml_train_d_022
grid: |
  XXXXXXX
  XXOSXXX
  P 2 XXX
  X1 XXXX
  P   XXX
  XDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
