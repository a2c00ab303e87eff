name: pa_train_b_011
grid: |
  XXDXXXX
  O  2 1X
  X  P  X
  XXX   X
  XXXSXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 50.00%'
