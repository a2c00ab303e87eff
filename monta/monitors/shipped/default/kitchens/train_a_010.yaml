name: train_a_010
grid: |
  XXXXXXXDX
  XXXX X  X
  XXXX2  SX
  XXX1 X  X
  XXXX X XX
  XXXXO  PX
  XXXXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 35.71%'
