name: pa_train_a_044
grid: |
  XDXXXX
  P  1PX
  X  XXX
  X2  XX
  XXOSXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 50.00%'
