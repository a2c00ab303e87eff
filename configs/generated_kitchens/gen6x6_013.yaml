name: gen6x6_013
grid: |
  XXXXXX
  XX2  X
  XXP DX
  XXX OX
  XX1  X
  XXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 37.50%'
