name: ml_train_d_003
grid: |
  XXXXXXX
  XSXXXXX
  P 2XXXX
  XX  PXX
  XX1  DX
  XXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 28.57%'
