name: gen9x7_005
grid: |
  XSXXXOXXX
  X X D 1XX
  X     XXX
  X X X  XX
  X    X XX
  XX2X X  X
  XXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 36.36%'
