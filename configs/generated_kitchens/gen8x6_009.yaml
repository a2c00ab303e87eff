name: gen8x6_009
grid: |
  XXXOXXPX
  XX 12  P
  XX    XX
  XXSXXDXX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 44.44%'
