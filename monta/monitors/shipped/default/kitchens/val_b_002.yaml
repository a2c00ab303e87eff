name: val_b_002
grid: |
  XXODPXXX
  XS1  XXX
  X X XXXX
  X2   XXX
  XX XXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50002, 8x6): fluency 30.00%'
