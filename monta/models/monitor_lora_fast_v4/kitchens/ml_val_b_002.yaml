name: ml_val_b_002
grid: |
  XXXOXXXX
  XXD XXXX
  XP 1 XXX
  XXXS2 PX
  XXXX  XX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 50.00%'
