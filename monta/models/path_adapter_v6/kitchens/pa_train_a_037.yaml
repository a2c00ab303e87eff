name: pa_train_a_037
grid: |
  XOXXXX
  P XXXX
  X SXXX
  X   2X
  X 1XDX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 25.00%'
