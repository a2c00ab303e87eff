name: gen7x7_014
grid: |
  XXXXXXX
  XXXX 1X
  XXXO  X
  XXXX2 X
  XXXXP P
  XXXD  X
  XXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 44.44%'
