name: pa_val_b_005
grid: |
  XXXXXXXX
  XXX   XX
  XXXP   X
  XXX  X X
  XD  X12X
  XXXXXX O
  XXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72002, 8x7): fluency 21.43%'
