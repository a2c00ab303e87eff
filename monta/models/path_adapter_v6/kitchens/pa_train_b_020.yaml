name: pa_train_b_020
grid: |
  XXXXXXX
  XX  XDX
  X X 2 O
  X     X
  X  X 1X
  XSXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 46.67%'
