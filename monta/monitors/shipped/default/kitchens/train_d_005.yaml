name: train_d_005
grid: |
  XXXOXXX
  X2   XX
  XSDP1 X
  XXXXP X
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 14.29%'
