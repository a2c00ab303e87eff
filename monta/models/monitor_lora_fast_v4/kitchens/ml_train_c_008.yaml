name: ml_train_c_008
grid: |
  XXXXXXXXXX
  XXXX     X
  XXXXX O XX
  XXXX D  2X
  XXXP    1X
  XXXXXX X S
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 44.44%'
