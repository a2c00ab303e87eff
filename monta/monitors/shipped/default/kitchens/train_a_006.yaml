name: train_a_006
grid: |
  XXXXXXXXX
  XOX X   D
  P      XX
  X X2 XXXX
  X XX1SXXX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 33.33%'
