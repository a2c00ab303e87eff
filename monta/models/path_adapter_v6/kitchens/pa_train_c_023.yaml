name: pa_train_c_023
grid: |
  XXXXXXXX
  X   OXXX
  P X  XXX
  XXDX XXX
  XX1  XXX
  XXSX2 XX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 8.33%'
