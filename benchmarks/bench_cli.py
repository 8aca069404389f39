"""Start-up of the command line: the quick commands as whole processes, against their target.

    python benchmarks/bench_cli.py [--repeat N]

Each command runs as a fresh ``python -m groundeffect ...`` (``groundeffect ...`` through an
installed entry point costs the same plus the launcher, e.g. pyenv's shim). Target: each under
0.3 s. ``python -X importtime -c 'import groundeffect.cli'`` shows where the import time goes;
tests/cli/test_cli_startup.py checks that these commands import none of numpy, scipy,
matplotlib, numba, control.
"""

from __future__ import annotations

import argparse
import sys

from machine import describe, python_env, whole_process

TARGET_S = 0.3

COMMANDS = [
    ["--help"],
    ["--version"],
    ["config", "show"],
    ["hs", "--CL-alpha", "3.2", "--CL-z", "-0.035", "--Cm-alpha", "-0.7", "--Cm-z", "0.003"],
]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="runs per command (default 7)")
    args = ap.parse_args(argv)
    env = python_env()
    base = whole_process([sys.executable, "-c", "pass"], repeat=args.repeat, env=env)
    print(f"python -c pass: median {base['wall_s']:.3f} s wall, {base['cpu_s']:.3f} s CPU")
    worst = 0.0
    for cmd in COMMANDS:
        # one warm-up run writes the bytecode cache, as a user's first run does
        whole_process([sys.executable, "-m", "groundeffect", *cmd], repeat=1, env=env)
        r = whole_process([sys.executable, "-m", "groundeffect", *cmd], repeat=args.repeat,
                          env=env)
        worst = max(worst, r["wall_s"])
        verdict = "meets" if r["wall_s"] < TARGET_S else "MISSES"
        print(f"groundeffect {' '.join(cmd)}: median {r['wall_s']:.3f} s wall (min "
              f"{r['wall_min_s']:.3f}), {r['cpu_s']:.3f} s CPU, over {r['runs']} runs; target "
              f"< {TARGET_S} s: {verdict} (load before {r['load_before']})")
    print(describe())
    return 0


if __name__ == "__main__":
    sys.exit(main())
