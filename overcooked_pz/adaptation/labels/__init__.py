"""Labels of a moment, computed, never hand-typed: :mod:`.oracle` (the planners' rule),
:mod:`.counterfactual` (simulate every candidate, keep the best) and :mod:`.live` (what goes wrong
in real games: parked partners, deadlocks, blocked interacts)."""
