name: pa_train_d_005
grid: |
  XXDOXXXXX
  X     2 S
  X1   X  X
  XXXX XXPX
  XXXX XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 40.00%'
