name: pa_train_a_019
grid: |
  XDXXXX
  S1   X
  P X  X
  XX  XX
  XX2OXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 30.00%'
