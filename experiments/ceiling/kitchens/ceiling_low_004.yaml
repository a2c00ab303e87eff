name: ceiling_low_004
grid: |
  XXSXXXXXX
  X    XXXX
  X2XX  XXX
  XPX    XX
  O    X  X
  XXX X  1X
  XXXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 33.33%'
