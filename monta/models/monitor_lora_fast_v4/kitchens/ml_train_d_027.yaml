name: ml_train_d_027
grid: |
  XOPXXXX
  X    1S
  X  2X X
  D  X  X
  XXX   X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 43.75%'
