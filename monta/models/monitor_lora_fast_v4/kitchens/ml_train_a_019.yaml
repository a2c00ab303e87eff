name: ml_train_a_019
grid: |
  XXXXXXXXX
  P  XXX XX
  XX    2XX
  XXD X SXX
  X1  OXXXX
  XX XXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
