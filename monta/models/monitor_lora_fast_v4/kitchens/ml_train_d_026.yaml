name: ml_train_d_026
grid: |
  XXDXXXX
  X   O X
  X X   X
  X2XX XX
  X X  1X
  XPXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 14.29%'
