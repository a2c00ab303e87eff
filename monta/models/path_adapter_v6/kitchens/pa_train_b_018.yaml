name: pa_train_b_018
grid: |
  XXOXXXX
  X   X2X
  X XXS D
  X     X
  P X X1X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 28.57%'
