name: pa_train_d_022
grid: |
  XXXXXXXXX
  XXXX 2  P
  XXS   XXX
  XXO  1XXX
  XXXXDXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 40.00%'
