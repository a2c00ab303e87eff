name: pa_train_d_015
grid: |
  XXXXXXXXX
  D 2 PXXXX
  X  P1XXXX
  X    XXXX
  XX XSXXXX
  XXOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 45.45%'
