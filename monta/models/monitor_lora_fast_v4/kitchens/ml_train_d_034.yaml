name: ml_train_d_034
grid: |
  XDXXXXX
  X21 XXX
  S   XXX
  O X PXX
  X  XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 40.00%'
