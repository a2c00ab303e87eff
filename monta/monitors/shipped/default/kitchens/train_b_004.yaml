name: train_b_004
grid: |
  XXXXXXXX
  XD XXXXX
  X 21X SX
  XX XP  X
  X     XX
  XXOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 46.15%'
