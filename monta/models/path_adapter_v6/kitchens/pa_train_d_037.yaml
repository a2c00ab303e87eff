name: pa_train_d_037
grid: |
  XPXXXOXXX
  X X 2 XXX
  S    P DX
  XXXX    X
  X    XX1X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 27.78%'
