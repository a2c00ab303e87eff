name: modes_low_001
grid: |
  XXXXXXXXX
  XXXXS   D
  XXXXX   P
  XXXXX 12X
  XXXXX X X
  XXXXXX  X
  XXXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 38.46%'
