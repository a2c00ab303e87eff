name: ml_train_b_001
grid: |
  XXXXXXXX
  XX1 2XXX
  XX XOXXX
  XX   PXX
  P  X XXX
  XSDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 20.00%'
