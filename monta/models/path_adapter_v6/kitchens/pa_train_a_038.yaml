name: pa_train_a_038
grid: |
  XXXPXX
  X    X
  O 1XXX
  XD  XX
  X 2  X
  XXPXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
