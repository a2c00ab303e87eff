name: monta_14
grid: |
  XTXXXXSXX
  P O  1  X
  D    X  X
  X  X    X
  XXX 2 X X
  XXXXXXXXX
orders:
- [onion, tomato]
notes: MonTA benchmark layout 14. Open left room joined to a right loop by 1-cell doors; pot, dishes and onions crowd the left wall's single-file strip.
