name: pa_train_c_046
grid: |
  XXXXXXXX
  XX1X DXX
  O  S XXX
  XX     X
  X X2X XX
  X    XXX
  XXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 29.41%'
