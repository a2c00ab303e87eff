name: pa_train_d_043
grid: |
  XXXXOXXSX
  P   2   X
  XX  X   X
  X  X1   X
  D XXX X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 42.86%'
