name: pa_train_d_023
grid: |
  XXXXXXXXX
  S  1 PXXX
  X  D 2XOX
  X X     X
  XX   XXXX
  XXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 35.29%'
