name: gen9x5_001
grid: |
  XXXXXXXXX
  XXXX  XXX
  XXXPX2 XX
  XXX 1 SXX
  XXXXDOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 28.57%'
