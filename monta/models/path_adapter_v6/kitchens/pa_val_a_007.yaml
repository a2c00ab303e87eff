name: pa_val_a_007
grid: |
  XXXXXX
  XO  XX
  D 2XXX
  P 1SXX
  XXXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 16.67%'
