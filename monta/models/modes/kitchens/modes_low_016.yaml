name: modes_low_016
grid: |
  XXXXXXXXX
  XXX12  XX
  XXXXXX  X
  XXXXX  DX
  XXXO X  X
  XXXX   PX
  XXXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 28.57%'
