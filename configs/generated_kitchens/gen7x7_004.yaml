name: gen7x7_004
grid: |
  XXXXXXX
  X     X
  X  S2XX
  XP  X X
  X1X   X
  X   O X
  XDPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 36.84%'
