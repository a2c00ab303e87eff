name: gen8x6_007
grid: |
  XXXXXXXX
  XXXXXXXX
  O XX2P S
  X X    X
  P 1 X XX
  XXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 16.67%'
