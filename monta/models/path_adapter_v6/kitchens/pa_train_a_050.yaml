name: pa_train_a_050
grid: |
  XXXXXX
  XD  1P
  XXX XX
  X 2  X
  P XX S
  XOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 10.00%'
