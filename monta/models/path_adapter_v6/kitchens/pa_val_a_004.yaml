name: pa_val_a_004
grid: |
  XXXPXX
  O   XX
  X XSXX
  D 1XXX
  X 2 XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 33.33%'
