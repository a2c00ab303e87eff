name: ml_train_d_028
grid: |
  XXDXXXX
  O 2XXXX
  P   SXX
  X1 PXXX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 42.86%'
