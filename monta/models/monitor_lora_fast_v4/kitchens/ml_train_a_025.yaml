name: ml_train_a_025
grid: |
  XXXXXXXXX
  XX2XXXXXX
  P 1  XXXX
  O  XXXXXX
  X XXXXXXX
  X     XXX
  XXDXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 30.77%'
