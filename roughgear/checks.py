"""Argument checks shared by the science modules: one rule and one message form each.

Every check raises :class:`~roughgear.errors.ConfigError` before any work is done, with a
one-line message that names the argument (or its key path), the value and what is
allowed::

    <name> = <value> is out of range; allowed: <what is allowed>
    <name> = <value> is not allowed; allowed: <what is allowed>    (wrong type or choice)
    <name> has shape <shape>; allowed: <what is allowed>           (arrays)

Scalar checks (:func:`positive`, :func:`in_range`, :func:`integer`) demand a real number
of a numeric type (a bool or a string is refused) and return it as a Python float or int.
Array checks (:func:`positive_values`, :func:`poisson_ratio`,
:func:`profile_fractal_dimension`, :func:`finite_vector`, :func:`increasing_grid`) take
anything numpy converts to float64, test every entry and return the float64 array; the
message quotes the first entry that fails.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from roughgear.errors import ConfigError

__all__ = [
    "choice",
    "finite_vector",
    "in_range",
    "increasing_grid",
    "instance",
    "integer",
    "is_real_number",
    "poisson_ratio",
    "positive",
    "positive_values",
    "profile_fractal_dimension",
]

_Choice = TypeVar("_Choice")


def _out_of_range(name: str, value: object, allowed: str) -> ConfigError:
    return ConfigError(f"{name} = {value!r} is out of range; allowed: {allowed}")


def _not_allowed(name: str, value: object, allowed: str) -> ConfigError:
    return ConfigError(f"{name} = {value!r} is not allowed; allowed: {allowed}")


def _with_unit(text: str, unit: str) -> str:
    return f"{text} {unit}" if unit else text


# --------------------------------------------------------------------------------------
# scalars
# --------------------------------------------------------------------------------------


def is_real_number(value: object) -> bool:
    """Whether ``value`` is a Python or numpy int or float (not a bool)."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def positive(name: str, value: object, *, unit: str = "") -> float:
    """A finite real number > 0.

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    value : object
        The value to check.
    unit : str, optional
        Unit quoted after the bound in the message (e.g. "Hz").

    Returns
    -------
    float

    Raises
    ------
    ConfigError
        If ``value`` is not a real number, not finite or <= 0.
    """
    allowed = _with_unit("a finite number > 0", unit)
    if not is_real_number(value):
        raise _not_allowed(name, value, allowed)
    if not (math.isfinite(value) and value > 0.0):
        raise _out_of_range(name, value, allowed)
    return float(value)


def _bound_text(low: float, high: float, low_open: bool, high_open: bool) -> str:
    lower = f"{low:g} {'<' if low_open else '<='} " if low > -math.inf else ""
    upper = f" {'<' if high_open else '<='} {high:g}" if high < math.inf else ""
    if lower and upper:
        return f"{lower}value{upper}"
    if lower:
        return f"a finite number {'>' if low_open else '>='} {low:g}"
    if upper:
        return f"a finite number {'<' if high_open else '<='} {high:g}"
    return "a finite number"


def in_range(
    name: str,
    value: object,
    low: float = -math.inf,
    high: float = math.inf,
    *,
    low_open: bool = False,
    high_open: bool = False,
    unit: str = "",
) -> float:
    """A finite real number within [low, high] (either end open on request).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    value : object
        The value to check.
    low, high : float, optional
        Bounds; an infinite bound is not quoted. Default: no bound.
    low_open, high_open : bool, optional
        Exclude the bound itself. Default False (closed).
    unit : str, optional
        Unit quoted at the end of the allowed range.

    Returns
    -------
    float

    Raises
    ------
    ConfigError
        If ``value`` is not a real number, not finite or outside the range.
    """
    allowed = _with_unit(_bound_text(low, high, low_open, high_open), unit)
    if not is_real_number(value):
        raise _not_allowed(name, value, allowed)
    above = value > low if low_open else value >= low
    below = value < high if high_open else value <= high
    if not (math.isfinite(value) and above and below):
        raise _out_of_range(name, value, allowed)
    return float(value)


def integer(name: str, value: object, minimum: int | None = None, *, odd: bool = False) -> int:
    """A Python or numpy integer (not a bool), optionally >= ``minimum`` and odd.

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    value : object
        The value to check.
    minimum : int or None, optional
        Smallest allowed value; default none.
    odd : bool, optional
        Require an odd number (e.g. the nodes of a composite Simpson rule).

    Returns
    -------
    int

    Raises
    ------
    ConfigError
        If ``value`` is not an integer, is below ``minimum`` or is even when ``odd``.
    """
    allowed = "an odd integer" if odd else "an integer"
    if minimum is not None:
        allowed += f" >= {minimum}"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise _not_allowed(name, value, allowed)
    if (minimum is not None and value < minimum) or (odd and value % 2 == 0):
        raise _out_of_range(name, value, allowed)
    return int(value)


def choice(name: str, value: Any, allowed: Sequence[_Choice]) -> _Choice:
    """One of a fixed set of values (typically the strings of a ``Literal``).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    value : object
        The value to check.
    allowed : sequence
        The allowed values, quoted in the message in this order.

    Returns
    -------
    object
        ``value``.

    Raises
    ------
    ConfigError
        If ``value`` is not among ``allowed``.
    """
    if value not in allowed:
        raise _not_allowed(name, value, ", ".join(repr(item) for item in allowed))
    return value


def instance(name: str, value: object, expected: type | tuple[type, ...]) -> None:
    """An instance of a class (or of one of several; ``type(None)`` reads "None").

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    value : object
        The value to check.
    expected : type or tuple of types
        The allowed classes, quoted by name in the message.

    Raises
    ------
    ConfigError
        If ``value`` is not an instance of ``expected``.
    """
    if not isinstance(value, expected):
        kinds = expected if isinstance(expected, tuple) else (expected,)
        names = " or ".join("None" if kind is type(None) else kind.__name__ for kind in kinds)
        raise ConfigError(f"{name} is a {type(value).__name__}; allowed: {names}")


# --------------------------------------------------------------------------------------
# arrays
# --------------------------------------------------------------------------------------


def _float_array(name: str, values: ArrayLike) -> NDArray[np.float64]:
    try:
        return np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise _not_allowed(name, values, "finite real numbers") from exc


def _entries(
    name: str,
    values: ArrayLike,
    inside: Callable[[NDArray[np.float64]], NDArray[np.bool_]],
    allowed: str,
) -> NDArray[np.float64]:
    """``values`` as float64 if every entry is finite and ``inside``; else quote the first."""
    array = _float_array(name, values)
    bad = ~(np.isfinite(array) & inside(array))
    if np.any(bad):
        # a Python float, so that the message reads -1.0, not np.float64(-1.0)
        first = float(array[bad].flat[0]) if array.ndim else float(array)
        raise _out_of_range(name, first, allowed)
    return array


def positive_values(
    name: str, values: ArrayLike, *, allow_zero: bool = False
) -> NDArray[np.float64]:
    """Every entry finite and > 0 (>= 0 with ``allow_zero``).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    values : array_like
        Any shape.
    allow_zero : bool, optional
        Accept 0. Default False.

    Returns
    -------
    numpy.ndarray
        ``values`` as float64 (not copied when already float64).

    Raises
    ------
    ConfigError
        If ``values`` is not numeric or an entry is non-finite or out of range.
    """
    if allow_zero:
        return _entries(name, values, lambda array: array >= 0.0, "finite, >= 0")
    return _entries(name, values, lambda array: array > 0.0, "finite, > 0")


def poisson_ratio(name: str, values: ArrayLike) -> NDArray[np.float64]:
    """Poisson ratios, every entry in (-1, 0.5] (the range of an isotropic solid).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    values : array_like
        Any shape.

    Returns
    -------
    numpy.ndarray
        ``values`` as float64.

    Raises
    ------
    ConfigError
        If ``values`` is not numeric or an entry lies outside (-1, 0.5].
    """
    return _entries(name, values, lambda nu: (nu > -1.0) & (nu <= 0.5), "-1 < nu <= 0.5")


def profile_fractal_dimension(name: str, values: ArrayLike) -> NDArray[np.float64]:
    """Profile fractal dimensions, every entry in (1, 2) (D = D3 - 1 of paper Eq. 1).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    values : array_like
        Any shape.

    Returns
    -------
    numpy.ndarray
        ``values`` as float64.

    Raises
    ------
    ConfigError
        If ``values`` is not numeric or an entry lies outside (1, 2).
    """
    return _entries(
        name, values, lambda d: (d > 1.0) & (d < 2.0), "1 < D < 2 (profile dimension D = D3 - 1)"
    )


def finite_vector(name: str, values: ArrayLike, minimum: int = 1) -> NDArray[np.float64]:
    """A 1-D array of at least ``minimum`` finite values (a signal, a grid).

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    values : array_like
        The values.
    minimum : int, optional
        Fewest values allowed. Default 1.

    Returns
    -------
    numpy.ndarray
        ``values`` as float64 (not copied when already float64).

    Raises
    ------
    ConfigError
        If ``values`` is not numeric, not 1-D, too short or holds a non-finite value.
    """
    array = _float_array(name, values)
    if array.ndim != 1 or array.size < minimum:
        raise ConfigError(
            f"{name} has shape {array.shape}; allowed: a 1-D array of >= {minimum} values"
        )
    if not np.all(np.isfinite(array)):
        raise ConfigError(f"{name} holds non-finite values; allowed: finite values")
    return array


def increasing_grid(name: str, values: ArrayLike) -> NDArray[np.float64]:
    """A grid: 1-D, at least 2 finite values, strictly increasing.

    Parameters
    ----------
    name : str
        Argument name or key path quoted in the message.
    values : array_like
        The grid nodes.

    Returns
    -------
    numpy.ndarray
        A float64 copy of ``values`` (the caller owns it).

    Raises
    ------
    ConfigError
        If ``values`` is not such a grid.
    """
    grid = np.array(finite_vector(name, values, 2))
    if not np.all(np.diff(grid) > 0.0):
        raise ConfigError(f"{name} is not strictly increasing; allowed: strictly increasing")
    return grid
