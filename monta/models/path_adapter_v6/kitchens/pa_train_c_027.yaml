name: pa_train_c_027
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXSX XX
  XXX 1 XX
  XXX 2 XX
  XXX   DX
  XXXOPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 50.00%'
