name: pa_val_b_007
grid: |
  XXXXXXXX
  XXXXX2XX
  XXXXO  X
  XXXX1 SX
  XXX    D
  XXXXX XX
  XXXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 40.00%'
