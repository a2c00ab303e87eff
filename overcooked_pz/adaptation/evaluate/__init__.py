"""``evaluate-modules``: :mod:`.config` (the YAML), :mod:`.run` (every model on every set),
:mod:`.metrics` (SR, who, regret, chance, intervals), :mod:`.closed_loop` (the path adapter's
rollout) and :mod:`.report` (tables, radar, files)."""
