name: pa_val_a_008
grid: |
  XXXXXX
  X    P
  X1D2XX
  X  O X
  XS   X
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 16.67%'
