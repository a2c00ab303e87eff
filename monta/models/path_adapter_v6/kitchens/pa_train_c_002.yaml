name: pa_train_c_002
grid: |
  XXXXSXXX
  XXX1   D
  XXXXX XX
  X      X
  XXXX 2 X
  XXXXP  X
  XXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 43.75%'
