name: modes_low_014
grid: |
  XXXXSDXXX
  O       X
  XX   XX X
  XX X1 XXX
  XP XX2 XX
  XXXX  XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 26.32%'
