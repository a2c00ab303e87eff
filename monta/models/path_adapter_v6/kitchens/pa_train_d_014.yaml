name: pa_train_d_014
grid: |
  XXXXXXXXX
  XXXXXSD X
  XXXX2 P X
  XXX   X1X
  XXXX    X
  XXXXOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
