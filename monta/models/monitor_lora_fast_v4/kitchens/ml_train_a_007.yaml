name: ml_train_a_007
grid: |
  XXXXXXXXX
  X2   PXXX
  X  X 1XXX
  O   XXXXX
  XX DXXXXX
  XXSXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 41.67%'
