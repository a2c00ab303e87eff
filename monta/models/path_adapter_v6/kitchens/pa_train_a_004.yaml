name: pa_train_a_004
grid: |
  XPXXXX
  X D XX
  X    O
  S2XX X
  X  1XX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 27.27%'
