name: pa_val_b_006
grid: |
  XXXXXXXX
  XDXXXXXX
  X OPXXXX
  S   1XXX
  XXX  2XX
  XX  XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 30.00%'
