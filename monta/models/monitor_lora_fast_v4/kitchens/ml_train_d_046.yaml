name: ml_train_d_046
grid: |
  XXXXXXX
  XO DXXX
  XX  XXX
  XXX21XX
  XXS  PX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 14.29%'
