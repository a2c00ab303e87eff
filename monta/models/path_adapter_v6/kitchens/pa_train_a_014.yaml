name: pa_train_a_014
grid: |
  XOXXXX
  X2   D
  X X1 X
  XPXX S
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 12.50%'
