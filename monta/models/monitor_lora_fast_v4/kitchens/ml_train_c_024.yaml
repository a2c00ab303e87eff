name: ml_train_c_024
grid: |
  XXXXXXXXXX
  X      O X
  XXX1 X   S
  X   DP X X
  XXX  XXX X
  XXXXP 2  X
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 29.17%'
