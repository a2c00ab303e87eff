name: pa_train_a_047
grid: |
  XXXXXX
  XXXXXX
  XXD1XX
  XXX  O
  XS  2X
  XXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 16.67%'
