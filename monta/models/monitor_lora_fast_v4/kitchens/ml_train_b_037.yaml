name: ml_train_b_037
grid: |
  XXXXPPXX
  XXS   XX
  XXX12XXX
  XXXX XXX
  XXX  OXX
  XXXXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 37.50%'
