name: pa_val_a_003
grid: |
  XXXDXX
  X2X1XX
  P    X
  S XP X
  XXXXOX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 12.50%'
