name: ml_train_c_027
grid: |
  XXXXXXXXXX
  X  X     X
  X OX XX XX
  X     SDXX
  X X XXXXXX
  X     2 1X
  XXXXXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 32.00%'
