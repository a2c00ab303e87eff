name: pa_train_d_019
grid: |
  XXXXXXXXX
  XXX SX XX
  XPX 1   O
  P  XX  DX
  XX    2XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 31.25%'
