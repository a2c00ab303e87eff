"""MonTA: a fast Monitor and slow LLM adapters for real-time human-robot collaboration in Overcooked.

From "Towards Real-time Adaptation of Embodied Agent in Human-Robot Collaboration". The agent,
:class:`monta.agent.MonTA`, is composed of named parts: :mod:`monta.strategy` (the whole game),
:mod:`monta.monitoring` (the fast monitor, modules in :mod:`monta.monitors`), :mod:`monta.decide`
(adapters, simulation or the learned chooser), :mod:`monta.fallback` and :mod:`monta.execute`,
configured by :class:`monta.config.MonTAConfig` (docs/monta.md). The models behind the modules sit
behind one interface, :mod:`monta.backends`.
"""
