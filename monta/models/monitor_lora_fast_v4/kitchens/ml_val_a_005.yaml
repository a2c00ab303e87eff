name: ml_val_a_005
grid: |
  XXXXXXXXX
  XXXXXXXXX
  XX XX  XX
  X  XXS  X
  X   1D PX
  XX X2   X
  XXXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 41.18%'
