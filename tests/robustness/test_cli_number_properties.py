"""Property: any value of any number option of the CLI ends in exit 0 with finite output, or in
exit 2 with one line on stderr (our error); never exit 1, a traceback, NaN or infinity in the
output, a stray warning line or a hang."""

from __future__ import annotations

import contextlib
import io
import re
import time

from _mutations import NASTY, fuzz_settings, number_text
from hypothesis import example, given
from hypothesis import strategies as st

from groundeffect.cli import main

#: (command line without the option, the option); cheap settings so that a case takes ~0.1 s.
CASES = [
    (("hs", "--CL-z", "0.02", "--Cm-alpha", "-1.9", "--Cm-z", "0.015"), "--CL-alpha"),
    (("hs", "--CL-alpha", "5.5", "--Cm-alpha", "-1.9", "--Cm-z", "0.015"), "--CL-z"),
    (("hs", "--CL-alpha", "5.5", "--CL-z", "0.02", "--Cm-z", "0.015"), "--Cm-alpha"),
    (("hs", "--CL-alpha", "5.5", "--CL-z", "0.02", "--Cm-alpha", "-1.9"), "--Cm-z"),
    (("hs",), "--height"),
    (("modes",), "--height"),
    (("modes", "--height", "1"), "--CD0"),
    (("modes", "--height", "1", "--controller"), "--gain"),
    (("modes", "--height", "1", "--controller", "--gain", "0.03"), "--Tv"),
    (("rootlocus", "height", "--points", "5"), "--z-start"),
    (("rootlocus", "height", "--points", "5"), "--z-end"),
    (("rootlocus", "height", "--points", "5"), "--CD0"),
    (("rootlocus", "height"), "--points"),
    (("rootlocus", "gain", "--points", "5"), "--height"),
    (("rootlocus", "gain", "--height", "1", "--points", "5"), "--Tv"),
    (("rootlocus", "gain", "--height", "1", "--points", "5"), "--gain-max"),
    (("vlm", "--height", "1"), "--alpha-deg"),
    (("vlm", "--alpha-deg", "2"), "--height"),
    (("vlm", "--alpha-deg", "2", "--height", "1"), "--q-hat"),
    (("vlm", "--alpha-deg", "2", "--height", "1"), "--deflection flap"),
    (("flare",), "--gain"),
    (("flare",), "--Tv"),
    (("flare",), "--glide-deg"),
    (("flare",), "--touchdown-height"),
    (("flare",), "--entry-height"),
    (("flare",), "--t-max"),
    (("airfoil", "naca2412", "--panels", "40"), "--alpha-deg"),
    (("airfoil", "naca2412", "--alpha-deg", "2", "--panels", "40"), "--height-over-chord"),
    (("airfoil", "naca2412", "--alpha-deg", "2", "--panels", "40"), "--pivot"),
    (("airfoil", "naca2412", "--alpha-deg", "2"), "--panels"),
    (("derivatives",), "--heights"),
    (("flare",), "--law-param V_R"),
]

_BAD_TOKEN = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)


def run(*args: str) -> tuple[int, str, str]:
    """The CLI in-process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(list(args))
            code = 0
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return code, out.getvalue(), err.getvalue()


def check_outcome(args: tuple[str, ...], code: int, out: str, err: str) -> None:
    assert code in (0, 2), (args, code, err[-500:])
    if code == 2:
        assert err.count("\n") == 1 and err.startswith("groundeffect: error: "), (args, err[:500])
        assert len(err) < 800, (args, err[:300])
    else:
        assert err == "", (args, err[:500])
        assert not _BAD_TOKEN.search(out), (args, out[:500])


def _argv(case: int, value: str) -> tuple[str, ...]:
    base, flag = CASES[case]
    if flag == "--deflection flap":
        return base + (f"--deflection=flap={value}",)
    if flag == "--law-param V_R":
        return base + (f"--law-param=V_R={value}",)
    if flag == "--heights":
        return base + (f"--heights={value},1",)
    return base + (f"{flag}={value}",)


@fuzz_settings(150)
@given(case=st.integers(0, len(CASES) - 1), value=number_text)
@example(case=0, value="1e308")  # hs --CL-alpha 1e308 ... --Cm-alpha 1e-308 printed -inf
@example(case=2, value="1e-308")
@example(case=18, value="1e308")  # vlm --q-hat 1e308 printed CL = +nan
@example(case=17, value="1e16")  # vlm --height 1e16 gave CD < 0
@example(case=30, value="1e300")  # derivatives --heights 1e300,1 gave a negative CD_0
@example(case=6, value="1e308")  # modes --CD0 1e308 exited 1
def test_cli_number_options_exit_0_finite_or_2_one_line(case, value):
    """150 generated cases plus 6 explicit ones from issue 14: one of the 32 number options
    (hs, modes, rootlocus height/gain, vlm, flare, airfoil, derivatives --heights) set to a
    drawn value (NaN, infinities, 1e308, subnormals, 4301-digit integers, malformed text,
    ordinary floats)."""
    args = _argv(case, value)
    t0 = time.perf_counter()
    code, out, err = run(*args)
    assert time.perf_counter() - t0 < 30.0, args
    check_outcome(args, code, out, err)


def test_every_nasty_number_on_the_options_of_hs():
    """The 37 nasty numbers of _mutations.NASTY on each of the 4 derivative options of hs
    (the issue's -inf case): 148 cases, each ~10 ms."""
    assert len(NASTY) == 37
    for case in range(4):
        for value in NASTY:
            args = _argv(case, value)
            check_outcome(args, *run(*args))
