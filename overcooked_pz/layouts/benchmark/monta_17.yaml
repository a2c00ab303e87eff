name: monta_17
grid: |
  XSXXDXOX
  P      X
  X  X X2X
  X1  X  X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'MonTA benchmark layout 17. A 1-wide corridor along the top lined by the pot, dishes, serving and onions, over two dead-end pockets: no passing.'
