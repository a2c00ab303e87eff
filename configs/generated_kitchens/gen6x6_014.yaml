name: gen6x6_014
grid: |
  XXXXXX
  XXXODX
  XXP 2X
  XXXS X
  XX 1 P
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 16.67%'
