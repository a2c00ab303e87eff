name: ml_train_c_039
grid: |
  XXXXXXXXXX
  O2  P X XX
  XS  X   XX
  X     X  X
  X XXX    X
  XD    X1XX
  XXXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 48.15%'
