name: ml_train_c_050
grid: |
  XXXXXXXSXX
  XX X    XX
  O  P  XX X
  XX     X X
  X   XX 21X
  X D  X  XX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 33.33%'
