name: ml_train_a_028
grid: |
  XXXXXXXXX
  XXXXSX  X
  XXXX  D X
  XXXXP   O
  XXXX  2 X
  XXXXX1XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 46.15%'
