name: pa_train_d_025
grid: |
  XXXDXXXXX
  XX  XXXXX
  XO  1XXXX
  X2X SXXXX
  X    XXXX
  XXPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 45.45%'
