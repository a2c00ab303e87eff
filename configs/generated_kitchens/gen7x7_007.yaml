name: gen7x7_007
grid: |
  XXXXXXX
  XXX PXX
  X1X 2XX
  O X X X
  X     X
  XX    D
  XXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 43.75%'
