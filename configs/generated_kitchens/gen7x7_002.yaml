name: gen7x7_002
grid: |
  XXOXXXX
  S  2XXX
  X1XX XX
  X     X
  XDX PXX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 36.36%'
