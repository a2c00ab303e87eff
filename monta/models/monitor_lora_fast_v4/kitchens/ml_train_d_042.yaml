name: ml_train_d_042
grid: |
  XPXXXXX
  X   1 X
  X2X XXX
  S X   X
  D XXOXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 16.67%'
