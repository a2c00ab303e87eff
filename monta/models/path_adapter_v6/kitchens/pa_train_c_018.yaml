name: pa_train_c_018
grid: |
  XXXXPXXX
  X X  X X
  X   X  X
  S X   XX
  X  O X X
  D2  1  X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 43.48%'
