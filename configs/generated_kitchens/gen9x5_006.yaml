name: gen9x5_006
grid: |
  XXPXXXDXX
  X      1X
  X 2X XX X
  X   X   X
  XXXOXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 29.41%'
