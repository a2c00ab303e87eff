name: pa_train_a_023
grid: |
  XXXXXX
  P    X
  X X1XX
  X  XOX
  XX  2X
  XXDXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 18.18%'
