name: gen9x5_002
grid: |
  XXPXPXXXX
  D   2 1XX
  XXXXS XXX
  XXXXXOXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 14.29%'
