name: gen9x5_004
grid: |
  XPXXXXXXX
  X  2  SXX
  X O D  XX
  XXXX1 XXX
  XXXXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 36.36%'
