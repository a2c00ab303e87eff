name: gen9x7_009
grid: |
  XXXXOXXXX
  XX  2XXXX
  X  XXXXXX
  X 1 SDXXX
  X   P  XX
  X     XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 50.00%'
