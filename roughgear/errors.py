"""Exception types of roughgear.

User mistakes (a config value out of range, a malformed data file) raise
:class:`ConfigError` or :class:`DataError` before any work starts; a stage whose
output is not physical raises :class:`NumericalError`. All three derive from
:class:`RoughgearError`, so a caller can catch every roughgear error at once.
"""

from __future__ import annotations

import reprlib
from typing import Any

__all__ = ["MAX_MESSAGE", "TALLY", "ConfigError", "DataError", "NumericalError", "RoughgearError",
           "cut_message", "short_repr"]

#: ``extra={TALLY: "what happened"}`` on a log record: an event of one run, not a fault, that
#: a job of many runs reports once (:func:`roughgear.scripting.script_logging`: an INFO line
#: per run in the job's log, one WARNING with the count on the terminal at the job's end),
#: so that a map job of hundreds of runs says it in one line
TALLY = "roughgear_tally"

#: Longest message of a config or data error, characters (an input can be of any size; its
#: message stays readable).
MAX_MESSAGE = 600


def cut_message(message: str) -> str:
    """``message`` cut to :data:`MAX_MESSAGE` characters."""
    return message if len(message) <= MAX_MESSAGE else f"{message[:MAX_MESSAGE - 3]}..."


# a value quoted in a message: a long string, list or number is shown cut, so that the
# message keeps room for what is allowed before :func:`cut_message` cuts it
_SHORT = reprlib.Repr()
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxlong, _SHORT.maxlist, _SHORT.maxtuple = 60, 60, 40, 8, 8
_SHORT.maxdict, _SHORT.maxset, _SHORT.maxfrozenset, _SHORT.maxlevel = 4, 8, 8, 2


def short_repr(value: Any) -> str:
    """``value``'s repr cut to a few dozen characters (a list to its first items)."""
    return _SHORT.repr(value)


class RoughgearError(Exception):
    """Base class of every error roughgear raises on purpose."""


class ConfigError(RoughgearError, ValueError):
    """A configuration value is missing, of the wrong type or out of range.

    The message is one line naming the key path, the value and what is allowed.
    """


class DataError(RoughgearError, ValueError):
    """An input data file is missing, malformed or holds non-finite values."""


class NumericalError(RoughgearError, ArithmeticError):
    """A computed result is non-finite or physically impossible."""
