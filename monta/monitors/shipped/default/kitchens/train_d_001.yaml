name: train_d_001
grid: |
  XXXXXXX
  X    2O
  XXX X X
  XXXDX P
  X 1   X
  XXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 23.08%'
