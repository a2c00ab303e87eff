name: pa_train_d_008
grid: |
  XXXXXXXXX
  X 2     X
  D   X X X
  XXS X O X
  XXXX1 P X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 33.33%'
