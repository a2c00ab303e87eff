name: pa_train_d_028
grid: |
  XXXXXXXXX
  XXP S XXX
  XX1  2XXX
  X  XO  XX
  XX   DXXX
  XXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 38.46%'
