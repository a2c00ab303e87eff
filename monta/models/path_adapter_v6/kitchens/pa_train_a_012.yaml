name: pa_train_a_012
grid: |
  XXXDXX
  X   XX
  X1  XX
  S P2XX
  X  XXX
  XXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 40.00%'
