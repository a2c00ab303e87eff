"""The base of every error caused by a user's input (a file, a config, a request).

The CLI prints these as one clear line and exits with status 2; anything else is a bug and keeps
its traceback.
"""


class UserError(ValueError):
    """Bad input: the message names the file, field and value."""


class StateError(UserError):
    """A state dictionary that does not describe a possible kitchen state. The message names the
    field (``objects[2].position``, ``players[0].held_object``, ``timestep``); ``field`` and
    ``reason`` keep both parts for callers that prefix their own path (a frame's ``state.``)."""

    def __init__(self, reason: str, field: str | None = None):
        self.field, self.reason = field, reason
        super().__init__(f"{field}: {reason}" if field else reason)
