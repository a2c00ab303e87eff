name: pa_train_a_027
grid: |
  XXXXXX
  XXXX1X
  XX D O
  XX   X
  X 2X X
  XXPXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
