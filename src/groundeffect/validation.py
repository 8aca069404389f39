"""Small input checks shared by every module; each raises :class:`InputError` with a message
that names the value and the fix."""

from __future__ import annotations

from typing import Iterable

import numpy as np

from groundeffect.errors import InputError


def require_finite(name: str, value, *, fix: str = "") -> None:
    """Raise InputError if ``value`` (scalar or array) is not numeric or holds NaN or infinity."""
    hint_number = f"; {fix}" if fix else "; give a number"
    if value is None or isinstance(value, (str, bytes)):
        raise InputError(f"{name} must be a number, got {value!r}{hint_number}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}{hint_number}") from None
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0] if arr.ndim else float(arr)
        hint = f"; {fix}" if fix else "; give a finite number"
        raise InputError(f"{name} must be finite, got {bad}{hint}")


def require_positive(name: str, value: float, *, unit: str = "", allow_zero: bool = False,
                     fix: str = "") -> float:
    """Return ``float(value)`` after checking it is finite and > 0 (or >= 0)."""
    require_finite(name, value, fix=fix)
    v = float(value)
    ok = v >= 0.0 if allow_zero else v > 0.0
    if not ok:
        limit = ">= 0" if allow_zero else "> 0"
        u = f" {unit}" if unit else ""
        hint = f"; {fix}" if fix else ""
        raise InputError(f"{name} must be {limit}, got {v:g}{u}{hint}")
    return v


def require_in_range(name: str, value: float, low: float, high: float, *, unit: str = "",
                     fix: str = "") -> float:
    """Return ``float(value)`` after checking ``low <= value <= high`` and finiteness."""
    require_finite(name, value, fix=fix)
    v = float(value)
    if not (low <= v <= high):
        u = f" {unit}" if unit else ""
        hint = f"; {fix}" if fix else ""
        raise InputError(f"{name} = {v:g}{u} is outside [{low:g}, {high:g}]{u}{hint}")
    return v


def as_finite_array(name: str, values: Iterable[float] | np.ndarray, *, ndim: int = 1) -> np.ndarray:
    """Convert to a float array of the given ndim, checking finiteness."""
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be numeric, got {values!r}") from exc
    if arr.ndim != ndim:
        raise InputError(f"{name} must be a {ndim}-D array, got shape {arr.shape}")
    require_finite(name, arr)
    return arr


#: Longest excerpt of a user's line or value quoted in an error message [characters].
EXCERPT_CHARS = 60


def excerpt(text, limit: int = EXCERPT_CHARS) -> str:
    """``repr`` of ``text`` cut to about ``limit`` characters (an error never echoes a 1 MB
    line)."""
    if isinstance(text, int) and abs(text).bit_length() > 3 * limit:
        return f"an integer of about {_digits(text)} digits"
    s = str(text)
    if len(s) <= limit:
        return repr(s)
    return repr(s[:limit]) + f" ... ({len(s)} characters)"


def is_number(token: str) -> bool:
    """True if ``token`` reads as a float (a word of a coordinate or AVL line)."""
    try:
        float(token)
    except (ValueError, OverflowError):
        return False
    return True


def _digits(n: int) -> int:
    """Decimal digits of ``n`` without converting it to text (Python refuses > 4300 digits)."""
    return int(abs(int(n)).bit_length() * 0.30103) + 1


def parse_number(value, name: str, bound=None, *, fix: str = "") -> float | int:
    """The one way a user's number is read: from a file's text, a TOML value or a flag.

    ``value``: str, int or float (bools refused). Refuses text that is not a number,
    integers too large for a float, NaN and infinities, and values outside ``bound``
    (a :class:`groundeffect.limits.Bound`, whose reason the message quotes). Returns an int
    for an integer bound, else a float. Raises :class:`InputError` naming ``name``.
    """
    hint = f"; {fix}" if fix else ""
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise InputError(f"{name} must be a number, got {excerpt(value)}{hint or '; give a number'}")
    if isinstance(value, (str, bytes)):
        text = value.decode("utf-8", "replace") if isinstance(value, bytes) else value
        try:
            v = float(text.strip())
        except ValueError:
            raise InputError(f"{name} must be a number, got {excerpt(text)}"
                             f"{hint or '; give a number such as 1.5'}") from None
    elif isinstance(value, (int, np.integer)):
        try:
            v = float(value)
        except OverflowError:
            raise InputError(f"{name} is an integer of about {_digits(value)} digits, too "
                             f"large for a number{hint or '; give a finite number'}") from None
    elif isinstance(value, (float, np.floating)):
        v = float(value)
    else:
        raise InputError(f"{name} must be a number, got {excerpt(value)}{hint or '; give a number'}")
    if not np.isfinite(v):
        raise InputError(f"{name} must be a finite number, got {excerpt(value)}"
                         f"{hint or '; give a finite number'}")
    if bound is None:
        return v
    u = f" {bound.unit}" if bound.unit else ""
    why = f" ({bound.why})" if bound.why else ""
    if bound.integer and v != int(v):
        raise InputError(f"{name} = {v:g} must be a whole number{why}{hint}")
    lo_ok = v > bound.low if bound.low_open else v >= bound.low
    hi_ok = v < bound.high if bound.high_open else v <= bound.high
    if not (lo_ok and hi_ok):
        lb = "(" if bound.low_open else "["
        rb = ")" if bound.high_open else "]"
        raise InputError(f"{name} = {v:g}{u} is outside {lb}{bound.low:g}, {bound.high:g}{rb}{u}"
                         f"{why}{hint}")
    return int(v) if bound.integer else v
