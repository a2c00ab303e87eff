name: train_b_007
grid: |
  XXXDXXXX
  XO   XXX
  XXXX PXX
  XXXX 21X
  XX   SXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 20.00%'
