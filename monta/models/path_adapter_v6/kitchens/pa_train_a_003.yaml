name: pa_train_a_003
grid: |
  XXXXXX
  XXSXXX
  X  PXX
  X 2DXX
  X 1XXX
  XOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 50.00%'
