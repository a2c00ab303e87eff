name: pa_val_a_005
grid: |
  XXXXXX
  XXXXXX
  D 21XX
  XO XXX
  X    X
  XXXSPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 25.00%'
