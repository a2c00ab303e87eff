name: pa_train_a_006
grid: |
  XXSXXX
  X  X1X
  XX   P
  X X  O
  X2   X
  XXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 30.77%'
