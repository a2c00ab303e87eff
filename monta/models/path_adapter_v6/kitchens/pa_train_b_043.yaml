name: pa_train_b_043
grid: |
  XXXXXXX
  X  DXXX
  X2 1SXX
  XX  PXX
  XX OXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 50.00%'
