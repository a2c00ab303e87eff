name: ml_val_a_007
grid: |
  XXXSXXXXX
  XXX  XXXX
  XXXX 1XXX
  XX2  XX X
  XXXX X  O
  XX     PX
  XXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 25.00%'
