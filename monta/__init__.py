"""MonTA: a fast Monitor and slow LLM adapters for real-time human-robot collaboration in Overcooked.

From "Towards Real-time Adaptation of Embodied Agent in Human-Robot Collaboration". The models
behind both sit behind one interface, :mod:`monta.backends`.
"""
