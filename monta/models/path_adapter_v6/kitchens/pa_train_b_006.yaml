name: pa_train_b_006
grid: |
  XXXXXXX
  XXXX XX
  X     S
  XX21X P
  O  DXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 27.27%'
