name: pa_train_c_015
grid: |
  XXXXXSXX
  XX     X
  XP PXO X
  XX XDX X
  XXXX  1X
  XXXXXX2X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 15.38%'
