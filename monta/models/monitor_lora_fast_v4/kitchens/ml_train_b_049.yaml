name: ml_train_b_049
grid: |
  XSXXXXXX
  X X OXXX
  D  2PXXX
  XX XXXXX
  XX 1XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 12.50%'
