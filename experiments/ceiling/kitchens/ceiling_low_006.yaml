name: ceiling_low_006
grid: |
  XXXXXXXXX
  XXXXXX DX
  XXXXXO XX
  XXXXX   X
  XSXXX12XX
  P     XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 25.00%'
