name: ml_train_a_024
grid: |
  XXDXXXXXX
  X   X PXX
  XX    XXX
  X   P X X
  X  1 XX2X
  O S     X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 50.00%'
