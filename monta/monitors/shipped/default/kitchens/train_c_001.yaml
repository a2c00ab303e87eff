name: train_c_001
grid: |
  XXXXXXXXXX
  XXXXXXXXXX
  XXXX   XXX
  X  X  XXXX
  X 2 1S  XX
  X X    XXX
  XXXPDXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40003, 10x7): fluency 38.89%'
