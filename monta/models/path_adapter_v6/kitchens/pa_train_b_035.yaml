name: pa_train_b_035
grid: |
  XXXXXXX
  X    XX
  X1 SX2X
  XX  X X
  XXP   O
  XXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 30.77%'
