"""The base of every error caused by a user's input (a file, a config, a request).

The CLI prints these as one clear line and exits with status 2; anything else is a bug and keeps
its traceback.
"""


class UserError(ValueError):
    """Bad input: the message names the file, field and value."""
