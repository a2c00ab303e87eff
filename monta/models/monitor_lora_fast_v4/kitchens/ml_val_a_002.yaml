name: ml_val_a_002
grid: |
  XXXXXXXXX
  X XXXXXXX
  P    XXXX
  O D XXXXX
  X 1X XXXX
  X    2 XX
  XXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 43.75%'
