name: pa_train_a_041
grid: |
  XXXXXX
  XXXXXX
  X1SDXX
  P2  XX
  X X OX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
