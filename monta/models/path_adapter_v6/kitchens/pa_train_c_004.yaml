name: pa_train_c_004
grid: |
  XXXXXXXX
  XXXXX XX
  XXXX12XX
  XXXXX  X
  XXO   DX
  XXXXS  X
  XXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 30.00%'
