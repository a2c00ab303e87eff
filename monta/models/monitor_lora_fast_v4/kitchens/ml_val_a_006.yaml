name: ml_val_a_006
grid: |
  XXXXXSXXX
  XX1X   DX
  XX X X OX
  X  2 X XX
  X X XXXXX
  XP   XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 29.41%'
