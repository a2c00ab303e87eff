name: pa_train_d_042
grid: |
  XXXXXXXSX
  X  X    X
  XP   X XX
  XX1X  O D
  XXXXX2  X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 17.65%'
