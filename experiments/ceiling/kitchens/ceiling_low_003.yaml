name: ceiling_low_003
grid: |
  XXXXXOXXX
  XX XD X2X
  XX P    X
  XX  X X X
  X X    SX
  X   XX 1X
  XXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 27.27%'
