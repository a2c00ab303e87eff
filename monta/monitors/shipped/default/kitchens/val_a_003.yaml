name: val_a_003
grid: |
  XXXXXXXXX
  S  1X   X
  XDX  X XX
  XP      X
  X X X XXX
  X   2XXXX
  XOXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50001, 9x7): fluency 36.36%'
