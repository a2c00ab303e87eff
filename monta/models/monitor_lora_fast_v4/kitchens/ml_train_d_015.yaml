name: ml_train_d_015
grid: |
  XXXDPSX
  X X1  O
  X  2XXX
  XX XXXX
  XX XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
