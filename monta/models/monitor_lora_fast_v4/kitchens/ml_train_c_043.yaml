name: ml_train_c_043
grid: |
  XXXXXXXXXX
  XD    X XX
  P  XX    X
  XXXX1 X  X
  XXXXXXXX X
  XXXXXXXO2X
  XXXXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 23.53%'
