name: pa_train_b_021
grid: |
  XOXXXXX
  X   DXX
  XX XXXX
  X21SXXX
  XX XXXX
  XXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 14.29%'
