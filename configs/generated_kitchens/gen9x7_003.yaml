name: gen9x7_003
grid: |
  XXXXXXXXX
  XOXXXXXXX
  X XXXX  X
  X XXXX12X
  X  XX P D
  XX      X
  XXSXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 25.00%'
