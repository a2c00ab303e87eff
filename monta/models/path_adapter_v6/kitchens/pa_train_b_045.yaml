name: pa_train_b_045
grid: |
  XXXXXOX
  XX    S
  X 2X1DX
  X XXXXX
  X  XXXX
  XXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 10.00%'
