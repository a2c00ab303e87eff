name: gen8x6_010
grid: |
  XXXXXOXX
  XXXX  XX
  XXXXX2PX
  XXXXS 1X
  XXX    X
  XXXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 33.33%'
