name: ml_val_a_008
grid: |
  XXXXOXXXX
  XXXS XXXX
  XX X    X
  X2  1X XX
  XX  XXXXX
  XXX    XX
  XXXDXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77001, 9x7): fluency 29.41%'
