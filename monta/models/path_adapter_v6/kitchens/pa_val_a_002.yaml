name: pa_val_a_002
grid: |
  XXOPXX
  X2  DX
  X1  XX
  XSXXXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 50.00%'
