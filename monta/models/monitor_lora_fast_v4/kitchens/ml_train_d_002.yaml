name: ml_train_d_002
grid: |
  XXXXXXX
  XXS 2XX
  XX X1 O
  XX   XX
  XXDX  X
  XXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 20.00%'
