name: monta_20
grid: |
  XXXTXXX
  X1X   X
  D   X S
  XX2X  O
  XXXXPXX
orders:
- [onion, tomato]
notes: 'MonTA benchmark layout 20. Cramped 1-wide zigzag: every feature opens onto a cell that is also the only way through.'
