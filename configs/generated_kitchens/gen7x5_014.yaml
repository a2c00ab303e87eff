name: gen7x5_014
grid: |
  XXXXXPX
  XXXX  S
  XXXD2XX
  XXXO 1P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 0, 7x5): fluency 20.00%'
