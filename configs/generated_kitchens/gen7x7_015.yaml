name: gen7x7_015
grid: |
  XOXXXXX
  D   XXX
  X X XXX
  X2 X XX
  X     S
  X 1XX P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 37.50%'
