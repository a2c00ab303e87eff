name: modes_low_003
grid: |
  XXPXXOSXX
  XX XD   X
  X     XXX
  XXX X2  X
  X 1 XX XX
  X X  XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 30.00%'
