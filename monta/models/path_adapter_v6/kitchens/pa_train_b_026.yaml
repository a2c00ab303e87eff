name: pa_train_b_026
grid: |
  XXXXXXX
  XX XXXX
  X 2XXXX
  XX  XXX
  XD 1 OX
  XXPXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 37.50%'
