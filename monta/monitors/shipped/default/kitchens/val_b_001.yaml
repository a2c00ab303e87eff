name: val_b_001
grid: |
  XXXXXXXX
  XXXXXX X
  XXXX1  S
  XXXXX2PX
  XXXD   O
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 50002, 8x6): fluency 25.00%'
