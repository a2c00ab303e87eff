name: modes_low_015
grid: |
  XXXXXXXXX
  X X1PXXOX
  X X  XX X
  X  2    X
  X X X X X
  X X D  XX
  XXXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 28.57%'
