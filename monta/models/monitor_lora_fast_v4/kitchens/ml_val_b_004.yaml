name: ml_val_b_004
grid: |
  XXXXXXXX
  XXXX   X
  X1    XX
  XXX P2 X
  XXS X  X
  XXXOXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 35.71%'
