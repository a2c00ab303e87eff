name: modes_low_004
grid: |
  XXXXXXOXX
  S   XX XX
  XX      X
  X X X2X X
  X    X1 X
  X X XXX X
  XXXPXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 30.43%'
