name: ml_train_a_004
grid: |
  XXXXXXXXX
  XXX 1XXXX
  XXDX   SX
  XX   XXXX
  XXXX2  XX
  XXXXO XXX
  XXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 16.67%'
