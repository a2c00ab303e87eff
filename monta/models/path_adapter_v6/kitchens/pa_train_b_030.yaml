name: pa_train_b_030
grid: |
  XXXXXDX
  X    2X
  XXXP1 X
  XXXX  X
  X     X
  XSXXXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 35.71%'
