name: modes_high_007
grid: |
  XXXPPXXX
  XXX    X
  O     1X
  XDX   XX
  XXXXX 2S
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 60.00%'
