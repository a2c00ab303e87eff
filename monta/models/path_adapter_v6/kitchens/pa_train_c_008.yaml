name: pa_train_c_008
grid: |
  XXSXXXXX
  XX1   XX
  XXXX  DX
  XXX  X2X
  XX  O  X
  X     PX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 27.78%'
