name: ml_train_d_014
grid: |
  XXXXXXX
  X   SXX
  XX XXXX
  XX  2PX
  XXP 1XX
  XXXODXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 22.22%'
