name: pa_train_c_049
grid: |
  XXXXXXXX
  XXXXXXXX
  X12    X
  X    X O
  XXXPX  D
  XXXXXSXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 46.15%'
