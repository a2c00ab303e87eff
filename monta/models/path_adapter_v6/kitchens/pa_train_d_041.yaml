name: pa_train_d_041
grid: |
  XXXXXXXXX
  XXXO  XXX
  XXXS 1XXX
  XXXXD  XX
  XXXX2   P
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 30.00%'
