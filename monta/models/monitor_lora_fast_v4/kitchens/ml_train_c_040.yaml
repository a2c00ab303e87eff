name: ml_train_c_040
grid: |
  XXXXXXXXXX
  XXXXXXXXXX
  XXXX SXXXX
  XXX  XOPXX
  X     1 XX
  XX 2X    X
  XXXXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 37.50%'
