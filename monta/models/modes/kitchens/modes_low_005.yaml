name: modes_low_005
grid: |
  XXXXXXXXX
  XXXX XXXX
  XX 2    P
  S   X OXX
  XX X XXXX
  X  1   XX
  XXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 36.84%'
