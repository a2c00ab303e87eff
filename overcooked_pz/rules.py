"""The rules of the kitchen: one pure function, ``step(layout, state, joint_action)``.

Exactly Overcooked-AI's ``get_state_transition``: interacts first, in player order, from
pre-move positions; then movement with collisions (any two players ending on one cell or swapping
cells keeps every player in place, new facings still apply); then the clock and cooking. Every
other module (environment, planners, agents, labels) calls this one or :func:`move_players`.

What a cell does on interact (hold an object, dispense an item, take a held object) comes from
the layout's tile table (:mod:`overcooked_pz.tiles`). Any number of players move and interact;
two limits come from Overcooked-AI, which defines them for two players only: the "useful"
pickup/drop events and the dish-pickup shaping reward (:func:`is_dish_pickup_useful`) never fire
with more players.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from overcooked_pz.constants import (
    ACTION_INTERACT,
    ACTION_STAY,
    DIRECTIONS,
    DISH,
    EVENT_TYPES,
    NUM_ACTIONS,
    ONION,
    POT,
    Pos,
)
from overcooked_pz.errors import StateError
from overcooked_pz.layout import Layout, LayoutError
from overcooked_pz.recipes import Recipe, RecipeBook
from overcooked_pz.state import ITEMS, Item, Obj, OvercookedState, PlayerState, Soup, make_player

Objects = Mapping[Pos, Obj]
"""Objects by cell (read-only)."""

_EMPTY_SOUP = Soup()


@dataclass(frozen=True, slots=True)
class StepInfo:
    """What a step produced, by player: sparse and shaped rewards and Overcooked-AI's events.

    ``fired`` lists the ``(event, player)`` pairs that happened; :attr:`events` expands them into
    Overcooked-AI's ``{event: [flag per player]}`` form on demand (most steps fire nothing).
    """

    sparse_by_agent: tuple[float, ...]
    shaped_by_agent: tuple[float, ...]
    fired: tuple[tuple[str, int], ...] = ()

    @property
    def events(self) -> dict[str, list[bool]]:
        n = len(self.sparse_by_agent)
        out = {e: [False] * n for e in EVENT_TYPES}
        for event, player in self.fired:  # a test kitchen's extra ingredient adds its own names
            out.setdefault(event, [False] * n)[player] = True
        return out

    @property
    def sparse(self) -> float:
        return sum(self.sparse_by_agent)

    @property
    def shaped(self) -> float:
        return sum(self.shaped_by_agent)


def initial_state(layout: Layout) -> OvercookedState:
    """The layout's start: its ``start_state`` if it has one, else players at their digits facing
    north, empty-handed, no objects, the layout's orders."""
    if layout.start_state is not None:
        try:  # checked against the kitchen: a start the rules could never reach is the file's error
            state = OvercookedState.from_dict(layout.start_state, layout=layout)
        except StateError as exc:
            raise LayoutError(f"start_state.{exc}" if exc.field else f"start_state: {exc}", layout.source) from None
        if not layout.start_state.get("all_orders"):
            state = _with_orders(state, layout)
        return state
    players = tuple(make_player(p, (0, -1)) for p in layout.start_positions)
    return OvercookedState(players, MappingProxyType({}), 0, layout.orders, layout.bonus_orders)


def _with_orders(state: OvercookedState, layout: Layout) -> OvercookedState:
    return OvercookedState(state.players, state.objects, state.timestep, layout.orders, layout.bonus_orders)


def check_joint_action(joint_action: Sequence[int], num_players: int) -> tuple[int, ...]:
    """The joint action as plain ints, or ValueError naming the player and the bad action."""
    if len(joint_action) != num_players:
        raise ValueError(f"expected {num_players} actions, got {len(joint_action)}: {list(joint_action)}")
    out = []
    for i, a in enumerate(joint_action):
        if isinstance(a, bool) or not isinstance(a, int) and not hasattr(a, "__index__"):
            raise ValueError(f"player {i}: action must be an integer 0..{NUM_ACTIONS - 1}, got {a!r}")
        a = int(a)
        if not 0 <= a < NUM_ACTIONS:
            raise ValueError(f"player {i}: action {a} out of range 0..{NUM_ACTIONS - 1}")
        out.append(a)
    return tuple(out)


def move_players(
    layout: Layout, players: Sequence[PlayerState], joint_action: Sequence[int]
) -> tuple[PlayerState, ...]:
    """Movement and the collision rule: the single implementation used everywhere.

    A direction action always turns the player; it moves only onto floor, and if any two
    players would end on one cell or swap cells, every player stays where it was."""
    if len(players) == 2:  # the common case, without the lists
        (p0, p1), (a0, a1) = players, joint_action
        if a0 >= ACTION_STAY and a1 >= ACTION_STAY:
            return tuple(players)
        by_cell = layout.moves_by_cell
        o0, o1 = p0.position, p1.position
        t0 = by_cell[o0][a0] if a0 < ACTION_STAY else o0
        t1 = by_cell[o1][a1] if a1 < ACTION_STAY else o1
        if is_collision((o0, o1), (t0, t1)):
            t0, t1 = o0, o1
        if a0 < ACTION_STAY and (t0 != o0 or DIRECTIONS[a0] != p0.orientation):
            p0 = make_player(t0, DIRECTIONS[a0], p0.held)
        if a1 < ACTION_STAY and (t1 != o1 or DIRECTIONS[a1] != p1.orientation):
            p1 = make_player(t1, DIRECTIONS[a1], p1.held)
        return (p0, p1)
    moves = layout.action_moves
    old = [p.position for p in players]
    targets = list(old)
    moved = False
    for k, (p, a) in enumerate(zip(players, joint_action)):
        if a < ACTION_STAY:
            targets[k] = moves[(p.position, a)]
            moved = True
    if not moved:
        return tuple(players)
    if is_collision(old, targets):
        targets = old
    out = []
    for p, t, a in zip(players, targets, joint_action):
        if a < ACTION_STAY:
            facing = DIRECTIONS[a]
            if t != p.position or facing != p.orientation:
                p = make_player(t, facing, p.held)
        out.append(p)
    return tuple(out)


def is_collision(old: Sequence[Pos], new: Sequence[Pos]) -> bool:
    """Two players ending on one cell, or two players swapping cells (Overcooked-AI's rule)."""
    n = len(new)
    if n == 2:
        return new[0] == new[1] or (new[0] == old[1] and new[1] == old[0])
    if len(set(new)) < n:
        return True
    return any(new[i] == old[j] and new[j] == old[i] for i in range(n) for j in range(i + 1, n))


def step(
    layout: Layout,
    state: OvercookedState,
    joint_action: Sequence[int],
    *,
    old_dynamics: bool = False,
    with_events: bool = True,
) -> tuple[OvercookedState, StepInfo]:
    """Advance the game one tick. Pure: ``state`` is never changed.

    ``joint_action`` holds one action index per player (0 N, 1 S, 2 E, 3 W, 4 stay, 5 interact);
    validate untrusted input with :func:`check_joint_action` first.
    """
    players = state.players
    objects = state.objects
    if ACTION_INTERACT in joint_action:
        players, objects, info = _resolve_interacts(layout, state, joint_action, old_dynamics, with_events)
    else:
        info = _QUIET.get(len(players)) or _quiet_info(len(players))
    players = move_players(layout, players, joint_action)
    if objects:
        objects = _cook(layout, objects, old_dynamics)
    return state.next_tick(players, objects), info


_QUIET = {n: StepInfo((0.0,) * n, (0.0,) * n) for n in range(1, 10)}


def _quiet_info(n: int) -> StepInfo:
    """The (shared, immutable) info of a step without interacts."""
    return _QUIET.get(n) or StepInfo((0.0,) * n, (0.0,) * n)


def _cook(layout: Layout, objects: Objects, old_dynamics: bool) -> Objects:
    """Every cooking soup advances one tick; under old dynamics a full idle pot starts first."""
    changed: dict[Pos, Obj] | None = None
    for pos in layout.pots:
        soup = objects.get(pos)
        if soup is None:
            continue
        tick = soup.cooking_tick
        if old_dynamics and tick < 0 and len(soup.ingredients) == 3:
            tick = 0
            soup = Soup(soup.ingredients, 0, layout.recipe_book.time(Recipe(soup.ingredients)))
        if tick >= 0 and tick < soup.cook_time:
            if changed is None:
                changed = dict(objects)
            changed[pos] = Soup(soup.ingredients, tick + 1, soup.cook_time)
    return objects if changed is None else MappingProxyType(changed)


@dataclass
class PotStates:
    """Overcooked-AI's ``get_pot_states``, read once before the interacts."""

    ready: int = 0
    cooking: int = 0
    partial: int = 0  # idle with 1-2 ingredients
    full_idle: int = 0  # idle with 3 ingredients

    @property
    def full(self) -> int:
        return self.ready + self.cooking + self.full_idle


def pot_states(layout: Layout, objects: Objects) -> PotStates:
    """Count the pots by state (ready, cooking, partial, full and idle)."""
    out = PotStates()
    for pos in layout.pots:
        soup = objects.get(pos)
        if soup is None:
            continue
        if soup.is_ready:
            out.ready += 1
        elif soup.is_cooking:
            out.cooking += 1
        elif len(soup.ingredients) >= 3:
            out.full_idle += 1
        elif soup.ingredients:
            out.partial += 1
    return out


def _resolve_interacts(
    layout: Layout,
    state: OvercookedState,
    joint_action: Sequence[int],
    old_dynamics: bool,
    with_events: bool,
) -> tuple[tuple[PlayerState, ...], Objects, StepInfo]:
    """Every interact, in player order, from the positions before the move; what each tile does
    comes from the layout's tile table (:mod:`overcooked_pz.tiles`)."""
    pots: PotStates | None = None  # read from the objects before the interacts, when first needed (rarely)
    players = list(state.players)
    objects = dict(state.objects)
    n = len(players)
    sparse = [0.0] * n
    shaped = [0.0] * n
    fired: list[tuple[str, int]] = []
    book = layout.recipe_book
    shaping = layout.shaping
    tiles = layout.tiles
    tile_of = tiles.tiles
    num_pots = len(layout.pots)
    for i, (player, action) in enumerate(zip(state.players, joint_action)):
        if action != ACTION_INTERACT:
            continue
        ox, oy = player.orientation
        target = (player.position[0] + ox, player.position[1] + oy)
        terrain = layout.terrain_by_pos[target]
        tile = tile_of[terrain]
        held = players[i].held
        here = objects.get(target)
        events: tuple[str, ...] = ()
        if tile.holds_object:
            if held is not None and here is None:
                if with_events:
                    pots = pots or pot_states(layout, state.objects)
                    events = _drop_events(held.name, i, players, pots, num_pots, tiles.ingredient_names)
                objects[target] = held
                players[i] = make_player(player.position, player.orientation, None)
            elif held is None and here is not None:
                if with_events:
                    pots = pots or pot_states(layout, state.objects)
                    events = _pickup_events(here.name, i, players, objects, pots, num_pots, tiles.ingredient_names)
                del objects[target]
                players[i] = make_player(player.position, player.orientation, here)
        elif tile.dispenses is not None and held is None:
            name = tile.dispenses
            pots = pots or pot_states(layout, state.objects)
            if with_events:
                events = _pickup_events(name, i, players, objects, pots, num_pots, tiles.ingredient_names)
            if name == DISH and is_dish_pickup_useful(players, objects, pots):
                shaped[i] += shaping["DISH_PICKUP_REWARD"]
            players[i] = make_player(player.position, player.orientation, ITEMS.get(name) or Item(name))
        elif terrain == POT and held is None:
            if not old_dynamics and here is not None and here.is_idle and here.ingredients:
                objects[target] = Soup(here.ingredients, 0, book.time(Recipe(here.ingredients)))
        elif terrain == POT and held is not None and held.name in tile.accepts:
            if held.name == DISH and here is not None and here.is_ready:
                events = ("soup_pickup",)
                del objects[target]
                players[i] = make_player(player.position, player.orientation, here)
                shaped[i] += shaping["SOUP_PICKUP_REWARD"]
            elif held.name != DISH:
                soup = _EMPTY_SOUP if here is None else here
                if not soup.is_full:
                    new_soup = Soup(soup.ingredients + (held.name,), -1, -1)
                    objects[target] = new_soup
                    players[i] = make_player(player.position, player.orientation, None)
                    shaped[i] += shaping["PLACEMENT_IN_POT_REW"]
                    if with_events:
                        events = _potting_events(state, book, soup, new_soup, held.name, tiles.ingredient_names)
        elif held is not None and held.name in tile.accepts:  # the serving cell takes a soup
            sparse[i] += book.order_value(held.recipe, state.all_orders, state.bonus_orders)
            players[i] = make_player(player.position, player.orientation, None)
            events = ("soup_delivery",)
        if with_events:
            fired += [(e, i) for e in events]
    info = StepInfo(tuple(sparse), tuple(shaped), tuple(fired))
    return tuple(players), MappingProxyType(objects), info


def is_dish_pickup_useful(players: Sequence[PlayerState], objects: Objects, pots: PotStates) -> bool:
    """Overcooked-AI's rule: no dish on a counter, and fewer dishes in hand than pots that are
    ready, cooking or idle with 1-2 items. Two players only (as in Overcooked-AI): False otherwise."""
    if len(players) != 2:
        return False
    if any(isinstance(o, Item) and o.name == DISH for o in objects.values()):
        return False
    in_hand = sum(1 for p in players if p.held is not None and p.held.name == DISH)
    return in_hand < pots.ready + pots.cooking + pots.partial


def _partner_holds(players: Sequence[PlayerState], i: int, name: str) -> bool:
    """Whether player ``i``'s partner holds ``name``. Two players only: the partner is ``1 - i``."""
    other = players[1 - i].held
    return other is not None and other.name == name


def _pickup_events(
    name: str,
    i: int,
    players: Sequence[PlayerState],
    objects: Objects,
    pots: PotStates,
    num_pots: int,
    ingredients: tuple[str, ...],
) -> tuple[str, ...]:
    """``<name>_pickup``, plus ``useful_<name>_pickup`` by Overcooked-AI's rule (two players only:
    with more, usefulness is undefined and never fires)."""
    events = (f"{name}_pickup",)
    if len(players) != 2:
        return events
    if name in ingredients:
        useful = not (pots.full == num_pots and not _partner_holds(players, i, DISH))
    elif name == DISH:
        useful = is_dish_pickup_useful(players, objects, pots)
    else:
        return events
    return events + (f"useful_{name}_pickup",) if useful else events


def _drop_events(
    name: str, i: int, players: Sequence[PlayerState], pots: PotStates, num_pots: int, ingredients: tuple[str, ...]
) -> tuple[str, ...]:
    """``<name>_drop``, plus ``useful_<name>_drop`` by Overcooked-AI's rule (two players only)."""
    events = (f"{name}_drop",)
    if len(players) != 2:
        return events
    if name in ingredients:
        useful = pots.full == num_pots and not _partner_holds(players, i, DISH)
    elif name == DISH:
        useful = pots.full == 0 and not _partner_holds(players, i, ONION)  # Overcooked-AI checks onions only
    else:
        return events
    return events + (f"useful_{name}_drop",) if useful else events


def _potting_events(
    state: OvercookedState, book: RecipeBook, old_soup: Soup, new_soup: Soup, name: str, ingredients: tuple[str, ...]
) -> tuple[str, ...]:
    """``potting_<name>`` and Overcooked-AI's optimal / viable / catastrophic / useless labels."""
    orders, bonus = state.all_orders, state.bonus_orders
    old_val = book.best_reachable_value(old_soup.recipe, orders, bonus, ingredients)
    new_val = book.best_reachable_value(new_soup.recipe, orders, bonus, ingredients)
    events = [f"potting_{name}"]
    if old_val == new_val:
        events.append(f"optimal_{name}_potting")
    if new_val > 0:
        events.append(f"viable_{name}_potting")
    if old_val > 0 and new_val == 0:
        events.append(f"catastrophic_{name}_potting")
    if old_val == 0:
        events.append(f"useless_{name}_potting")
    return tuple(events)
