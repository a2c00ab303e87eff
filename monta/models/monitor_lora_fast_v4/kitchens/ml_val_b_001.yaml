name: ml_val_b_001
grid: |
  XXXXXXXX
  XXXS XXX
  XXX    X
  XXOX X D
  XX1  2XX
  XXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 27.27%'
