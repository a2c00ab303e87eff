name: train_a_004
grid: |
  XXXXXXXXX
  XX O2 X X
  X    X  X
  S X X X X
  XX      X
  X   P 1 X
  XXDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 46.15%'
