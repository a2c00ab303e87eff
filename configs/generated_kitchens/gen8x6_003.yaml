name: gen8x6_003
grid: |
  XXXXXXXX
  XXXXS2XX
  XXXX  PX
  XXXXX 1X
  XXXD   O
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 37.50%'
