name: ml_train_d_041
grid: |
  XXXXXDX
  XXXO  X
  X2X 1 X
  X   XSX
  X     X
  XPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 42.86%'
