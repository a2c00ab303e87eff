name: pa_train_d_016
grid: |
  XXXXXXXXX
  XXX XX XX
  XO  X  2X
  XXX  1DPX
  X   X   S
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
