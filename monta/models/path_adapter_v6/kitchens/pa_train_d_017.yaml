name: pa_train_d_017
grid: |
  XXXXXXXXX
  XXXX OX X
  X XX  X X
  D  X 1P X
  X2      X
  XXXSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 44.44%'
