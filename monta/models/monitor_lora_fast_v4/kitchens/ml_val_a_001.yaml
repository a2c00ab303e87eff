name: ml_val_a_001
grid: |
  XXXXXXXXX
  XXX  XDXX
  X  X   SX
  X X2   XX
  P   1XXXX
  XOXPXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 43.75%'
