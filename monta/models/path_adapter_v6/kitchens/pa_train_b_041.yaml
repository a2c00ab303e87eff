name: pa_train_b_041
grid: |
  XXXPXXX
  XSX XXX
  O1  XXX
  XD2 XXX
  X  XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 25.00%'
