name: train_a_009
grid: |
  XDXXPXXXX
  X X1 XXXX
  X    OXXX
  XXXX    X
  XXXXXX SX
  XXXXXX2XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 23.08%'
