name: pa_train_b_034
grid: |
  XXXXXPX
  XXXXX1X
  XSX   O
  X  2XXX
  XXP   X
  XXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 10.00%'
