name: gen9x5_007
grid: |
  XXXXXOXXX
  XX    2 S
  D  XX1P X
  XXXXX X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 16.67%'
