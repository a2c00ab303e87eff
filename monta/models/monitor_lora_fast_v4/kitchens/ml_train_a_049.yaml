name: ml_train_a_049
grid: |
  XXXXXXXXX
  XXP XXXXX
  XXX OXXXX
  XX1 XXSXX
  XX   2 XX
  X    XXXX
  XXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 46.15%'
