name: pa_train_a_029
grid: |
  XXXXXX
  XXXXXX
  XXX1XX
  XP  XX
  XD 2 X
  XXXOSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 16.67%'
