name: ml_val_b_006
grid: |
  XXXSXXXX
  X      D
  O  XX1XX
  XX2  XXX
  X  P   X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 23.53%'
