name: gen7x7_001
grid: |
  XOXXXXX
  X X X X
  X 2  1X
  XD  P X
  S   X X
  X X X X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 38.89%'
