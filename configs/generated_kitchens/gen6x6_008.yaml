name: gen6x6_008
grid: |
  XXXXXX
  O2   S
  X1 X D
  XXX  X
  X    P
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 4, 6x6): fluency 30.77%'
