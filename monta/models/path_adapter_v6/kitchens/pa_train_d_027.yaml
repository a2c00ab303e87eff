name: pa_train_d_027
grid: |
  XXXXXXXXX
  XX   SX1X
  XXDX2 X P
  XXXXX   X
  XX    X X
  XXXXOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 20.00%'
