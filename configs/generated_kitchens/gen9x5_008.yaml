name: gen9x5_008
grid: |
  XXXXXXXXX
  XX DXXXXX
  O 1 XXXXX
  X  2PXXXX
  XSXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 42.86%'
