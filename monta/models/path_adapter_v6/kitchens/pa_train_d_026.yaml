name: pa_train_d_026
grid: |
  XXXXXXXOX
  XXXX1DX X
  XXXX   2P
  XXXXX X S
  XXXXX X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 30.00%'
