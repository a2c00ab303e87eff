name: modes_low_009
grid: |
  XXXXXXXXX
  XX  XXXXX
  X2   XXXX
  P XS  XXX
  X 1XX XXX
  X DX    X
  XXXXOXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 29.41%'
