name: monta_19
grid: |
  XXXSXXXXX
  X      XX
  X  XX   X
  XXXX1O XX
  X   2   X
  XPXXXXDXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 19. An open top room and a 1-wide bottom corridor joined by one doorway; the pot is served only from the corridor's dead end, where an agent that has just added an onion is shut in by its partner bringing the next one, so two greedy agents deadlock.
