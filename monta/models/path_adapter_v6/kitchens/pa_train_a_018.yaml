name: pa_train_a_018
grid: |
  XXSXPX
  X2   O
  XP1  X
  XXXX X
  XXXX D
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 44.44%'
