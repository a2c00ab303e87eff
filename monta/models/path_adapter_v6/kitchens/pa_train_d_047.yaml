name: pa_train_d_047
grid: |
  XXXXXXXXX
  XXX   X X
  XXX 2X  X
  XX1X X XX
  X       D
  XPXOXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 27.78%'
