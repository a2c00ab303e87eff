name: ml_train_a_027
grid: |
  XXXXXXXXX
  XX   X1XX
  XX X   XX
  X     XXX
  XXX X   D
  XX2 X   S
  XXXOXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 50.00%'
