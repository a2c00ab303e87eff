name: ml_train_c_010
grid: |
  XXXXPXXXXX
  X 1X 2XDXX
  X PX     X
  X     X SX
  X XX XX XX
  X   XXX XX
  XXXOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 34.78%'
