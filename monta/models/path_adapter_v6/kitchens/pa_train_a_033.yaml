name: pa_train_a_033
grid: |
  XXXXXX
  XXXXXX
  XXX1DX
  O  2 P
  XS  XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 42.86%'
