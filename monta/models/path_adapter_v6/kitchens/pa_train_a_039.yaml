name: pa_train_a_039
grid: |
  XXXXXX
  XXXXXX
  XO2  X
  P  1 D
  XXX SX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 50.00%'
