name: ml_train_b_036
grid: |
  XXXXXXXX
  XXXXX XX
  XXXX2  X
  X XSPX X
  O     1X
  XDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
