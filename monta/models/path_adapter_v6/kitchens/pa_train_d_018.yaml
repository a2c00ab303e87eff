name: pa_train_d_018
grid: |
  XXXXXXXXX
  XXP SXXXX
  XX2   OXX
  P X1 XXXX
  X   XXXXX
  XXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 36.36%'
