name: ml_train_c_028
grid: |
  XXXXXXXOXX
  X   XX   X
  XXX1X   PX
  XD 2  X XX
  XXX   XXXX
  XXX S  XXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 38.10%'
