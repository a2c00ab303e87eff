name: monta_07
grid: |
  XXXXXXSXX
  X       O
  XX  X1  P
  XX X    P
  XX2     X
  XXXXXXDXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 7. Open-ish room with two pots and onions on the right wall; only the corner passages to serving and dishes make the agents take turns.
