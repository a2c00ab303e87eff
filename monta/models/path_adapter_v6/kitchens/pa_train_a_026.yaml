name: pa_train_a_026
grid: |
  XXXXXX
  X1 X X
  XS   X
  X2 X P
  XO   X
  XXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 50.00%'
