name: train_a_001
grid: |
  XXXXXXXXX
  XXXP   XX
  XXXX P  S
  X DXX X X
  X   2   X
  XXX X1X X
  XXXXXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 26.32%'
