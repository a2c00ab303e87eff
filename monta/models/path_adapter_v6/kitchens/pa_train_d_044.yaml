name: pa_train_d_044
grid: |
  XXXXXXXXX
  X   DXXXX
  X P2  SXX
  X1 O XXXX
  X XP XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 25.00%'
