name: pa_train_a_030
grid: |
  XXXXXX
  O SDXX
  P   XX
  X1  XX
  X X 2X
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 40.00%'
