name: ml_train_b_045
grid: |
  XXDXXXXX
  XP   OXX
  XXXS  2P
  XXXX XXX
  XXXX1XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
