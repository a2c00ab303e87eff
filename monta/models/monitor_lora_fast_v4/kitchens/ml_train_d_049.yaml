name: ml_train_d_049
grid: |
  XOXXXXX
  X     D
  X  1 PX
  X2X XSX
  XXP   X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 35.71%'
