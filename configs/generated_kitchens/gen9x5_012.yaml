name: gen9x5_012
grid: |
  XXXDXXXXX
  P 1 XXXPX
  XX      O
  XX 2X XXX
  XXSXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 33.33%'
