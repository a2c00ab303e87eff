name: pa_train_d_013
grid: |
  XXXXXXXPX
  XX X    X
  XX  XO  X
  XXX  2 XX
  XXXX1D  X
  XXXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
