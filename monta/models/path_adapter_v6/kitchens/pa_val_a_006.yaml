name: pa_val_a_006
grid: |
  XXXXPX
  XX   D
  XXSO1X
  X 2  X
  XXX XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 72001, 6x6): fluency 33.33%'
