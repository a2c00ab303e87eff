name: ml_train_b_038
grid: |
  XXXXXDXX
  X  X  XX
  XX   XOX
  XP2    X
  XXXP 1XX
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 35.71%'
