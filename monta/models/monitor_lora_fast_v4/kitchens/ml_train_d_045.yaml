name: ml_train_d_045
grid: |
  XXXXXXX
  XXXS  X
  X    XX
  X X 2XX
  X 1DXXX
  XOPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 27.27%'
