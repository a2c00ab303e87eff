name: ml_train_a_012
grid: |
  XXXXXSXXX
  X  X  2 X
  P XP DXXX
  X     XXX
  X XXXX XX
  X     1XX
  XXXXXXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 19.05%'
