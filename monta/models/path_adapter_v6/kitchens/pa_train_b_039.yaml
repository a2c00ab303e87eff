name: pa_train_b_039
grid: |
  XXXXXXX
  XXS   X
  XXP X X
  XXX1 2D
  XXXXOXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 50.00%'
