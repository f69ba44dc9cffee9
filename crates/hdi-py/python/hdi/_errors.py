"""The exceptions of hdi. Every message is one line, the command line's own."""

from __future__ import annotations


class ConfigError(ValueError):
    """A bad key or value: a value of the wrong type or out of its valid range,
    parameters that do not fit together, an unreadable config, a bad design, shard or
    study folder. The message is the one `hdi` prints (less the ``--set KEY=VALUE: ``
    before a value the command line would have taken from ``--set``)."""


class UnknownKeyError(ConfigError, KeyError):
    """A key that no parameter has (also a ``KeyError``). The message names the key
    and the keys that exist there."""

    def __str__(self) -> str:
        # A KeyError shows the repr of its argument; this one shows the message.
        return str(self.args[0]) if self.args else ""


class RunError(RuntimeError):
    """A run that could not go on: chattering, a non-finite state."""


class StudyError(RuntimeError):
    """A study that failed for another reason than its input (files, plots)."""


__all__ = ["ConfigError", "RunError", "StudyError", "UnknownKeyError"]
