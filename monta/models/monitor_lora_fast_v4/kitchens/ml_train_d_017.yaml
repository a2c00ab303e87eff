name: ml_train_d_017
grid: |
  XXXXXXX
  O2 XXXX
  S    XX
  XP   DX
  XXX1XXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
