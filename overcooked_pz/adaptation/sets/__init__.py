"""The benchmark's frame sets: :mod:`.generate` (balanced, split by layout), :mod:`.curated` (the
committed sets under ``scenarios/``), :mod:`.harvest` and :mod:`.harvest_config` (moments of played
games), :mod:`.human` (moments of the 2019 human games) and :mod:`.dedup` (the keys that keep
evaluation frames out of every training set)."""
