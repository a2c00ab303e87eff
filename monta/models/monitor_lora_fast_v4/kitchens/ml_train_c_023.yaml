name: ml_train_c_023
grid: |
  XXXXSXOXXX
  X  X   XXX
  X     X  X
  X  XX2  XX
  X XX   XXX
  X 1 XX  DX
  XPXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 26.92%'
