name: ml_train_d_021
grid: |
  XXXXXXX
  X 1POXX
  X D2 XX
  X   XXX
  X X XXX
  XXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 20.00%'
