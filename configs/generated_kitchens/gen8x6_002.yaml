name: gen8x6_002
grid: |
  XXXXXXXX
  XXXXXS X
  XXXX  2O
  XXXXD1PX
  XXXX   X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 50.00%'
