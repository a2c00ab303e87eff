name: pa_train_a_032
grid: |
  XXXXXX
  XSPXPX
  X  2 X
  O1 X X
  X   DX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 40.00%'
