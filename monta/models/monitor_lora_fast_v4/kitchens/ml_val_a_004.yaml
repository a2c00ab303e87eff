name: ml_val_a_004
grid: |
  XXXXXXXXX
  XXXXXXXOX
  XX1XXXX X
  XS   X 2X
  XXXX X PX
  D       X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 12.50%'
