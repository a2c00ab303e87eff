name: ml_train_d_039
grid: |
  XXXXXXX
  X  XXXX
  XD  XXX
  P2 S OX
  X   1 X
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
