name: gen7x5_002
grid: |
  XXPXOXX
  X    DX
  S 1 X X
  XX  2 X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 41.67%'
