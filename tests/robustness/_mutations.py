"""Hypothesis strategies shared by the robustness tests: nasty numbers and text mutations.

A mutation fuzzer in miniature: a valid file is changed by one to three edits (a number
replaced by a nasty one, a line deleted, duplicated or swapped, random text inserted, the file
cut short), the way the fuzzer of issue 14 found its 13 kinds of internal error.
"""

from __future__ import annotations

import math
import os
import re
import warnings
from contextlib import contextmanager

import numpy as np
from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st

#: Cases per property test; GROUNDEFFECT_FUZZ_EXAMPLES=5000 turns the suite into a fuzzer.
EXAMPLES = int(os.environ.get("GROUNDEFFECT_FUZZ_EXAMPLES", "0")) or None


def fuzz_settings(default: int):
    """Deterministic settings (the same cases every run: a regression suite, not a lottery),
    no deadline (timing under load varies), ``default`` cases unless overridden."""
    n = EXAMPLES or default
    return settings(max_examples=n, deadline=None, derandomize=EXAMPLES is None,
                    database=None, suppress_health_check=list(HealthCheck),
                    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.shrink])


#: Numbers that broke something once, in the text forms a file or a flag can hold.
NASTY = ["nan", "NaN", "inf", "-inf", "+inf", "1e308", "-1e308", "1e309", "1.7976931348623157e308",
         "1e-308", "-1e-308", "5e-324", "0", "-0", "0.0", "1e16", "1e300", "1e200", "3e-19",
         "1e-12", "-1", "-5", "2", "1e6", "1e9", "10" + "0" * 400, "9" * 4301, "0x10", "1_0",
         "", "1e", "--1", "+-3", ".", "1.2.3", "١٢", "1e-400"]

number_text = st.one_of(
    st.sampled_from(NASTY),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(min_value=-1e6, max_value=1e6).map(lambda v: f"{v:.6g}"),
    st.integers(min_value=-(10 ** 30), max_value=10 ** 30).map(str),
    st.integers(min_value=0, max_value=20).map(str),
)

_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
_junk = st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=12)


@st.composite
def mutated(draw, text: str, *, numbers_only: bool = False, max_edits: int = 3) -> str:
    """``text`` after one to ``max_edits`` random edits (see the module docstring)."""
    lines = text.splitlines()
    for _ in range(draw(st.integers(1, max_edits))):
        kinds = ["number"] if numbers_only else ["number", "number", "number", "delete",
                                                 "duplicate", "swap", "insert", "truncate"]
        kind = draw(st.sampled_from(kinds))
        if not lines:
            break
        k = draw(st.integers(0, len(lines) - 1))
        if kind == "number":
            hits = [(k2, m) for k2, line in enumerate(lines) for m in _NUMBER.finditer(line)]
            if not hits:
                continue
            k2, m = hits[draw(st.integers(0, len(hits) - 1))]
            line = lines[k2]
            lines[k2] = line[:m.start()] + draw(number_text) + line[m.end():]
        elif kind == "delete":
            del lines[k]
        elif kind == "duplicate":
            lines.insert(k, lines[k])
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[k], lines[j] = lines[j], lines[k]
        elif kind == "insert":
            pos = draw(st.integers(0, len(lines[k])))
            lines[k] = lines[k][:pos] + draw(_junk) + lines[k][pos:]
        else:
            lines = lines[: k + 1]
    return "\n".join(lines) + "\n"


@contextmanager
def warnings_are_errors():
    """Any warning (numpy's RuntimeWarning included) raised as an exception: a stray warning
    is a failure of the property, never silently passed."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def all_finite(*values) -> bool:
    """True if every value (numbers, arrays, lists, dicts of them) is finite."""
    for v in values:
        if isinstance(v, dict):
            if not all_finite(*v.values()):
                return False
            continue
        arr = np.asarray(v, dtype=complex)
        if not np.all(np.isfinite(arr)):
            return False
    return True


def is_finite_number(v) -> bool:
    return isinstance(v, (int, float)) and math.isfinite(v)
