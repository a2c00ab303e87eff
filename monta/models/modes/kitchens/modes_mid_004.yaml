name: modes_mid_004
grid: |
  XXXXXXXXX
  XXXXXXXXX
  XXX1O XXX
  XXX    XX
  XX      S
  X2 DX X P
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 43.75%'
