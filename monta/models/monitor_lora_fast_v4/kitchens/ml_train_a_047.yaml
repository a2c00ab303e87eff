name: ml_train_a_047
grid: |
  XXXOXXXXX
  XX  1DX X
  XXS XX  X
  XXX X X X
  X     P X
  X X X 2 X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
