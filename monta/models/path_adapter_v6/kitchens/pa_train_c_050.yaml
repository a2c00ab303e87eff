name: pa_train_c_050
grid: |
  XXXXXDXX
  XXS X XX
  XX     X
  XX P  2X
  XX1XXX X
  XXOXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 38.46%'
