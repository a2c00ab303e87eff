name: pa_train_a_015
grid: |
  XXXXDX
  P  P X
  X X  X
  O   XX
  X  21X
  XXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 30.77%'
