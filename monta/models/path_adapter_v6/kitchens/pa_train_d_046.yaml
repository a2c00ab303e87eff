name: pa_train_d_046
grid: |
  XXXXPXXXX
  X 2 1XXXX
  X    OXXX
  X X SXXXX
  X X  DXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 38.46%'
