"""The planner signals MonTA's learned parts read, one module per input: :mod:`.situation` (one
vector per moment: the feature monitor's input) and :mod:`.candidate_rows` (one row per (moment,
candidate adaptation): the learned chooser's and the strategy model's input). Both ``decide`` and
``strategy`` may import this package; it imports neither."""
