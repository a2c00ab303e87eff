name: monta_19
grid: |
  XXXOSXXXX
  XX2     X
  X  X X1 X
  X  X  X X
  XXX  X  X
  XXXXDXXPX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 19. Tight maze of 1-wide corridors and dead ends; the pot is at the end of a long dead-end column, where two greedy agents deadlock.
