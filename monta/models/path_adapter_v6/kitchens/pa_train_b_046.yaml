name: pa_train_b_046
grid: |
  XXXPXXX
  XXX 1XX
  XX    X
  XX2 DOX
  XXSXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 37.50%'
