name: train_c_007
grid: |
  XPXXSXXXXX
  O    2XXXX
  X 1X DXXXX
  XXX  XXXXX
  XX   XXXXX
  XXX XXXXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 50.00%'
