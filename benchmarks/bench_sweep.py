"""Cases per second of a design sweep vs workers (local pool, and Dask distributed in-process).

    python benchmarks/bench_sweep.py [--cases 16] [--workers 1,2]

Runs examples/wig_sweep.toml's base craft over a grid of ``--cases`` cases (tail volume x tail
height) at 3 heights, once per worker count with the local pool and once on an in-process Dask
LocalCluster, each into a fresh folder, and prints whole-run wall time and cases per second
with the machine beside them. The first run also pays the compiled kernels' cache load in each
worker process; a pool's start-up is part of its wall time.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from machine import describe  # noqa: E402  (benchmarks/machine.py: CPU, threads, load)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=16)
    ap.add_argument("--workers", default="1,2")
    args = ap.parse_args()
    from groundeffect.sweeps.runner import run_sweep
    from groundeffect.sweeps.spec import load_sweep

    n = max(2, int(math.isqrt(args.cases)))
    m = max(1, args.cases // n)
    tmp = Path(tempfile.mkdtemp(prefix="bench_sweep_"))
    sweep = tmp / "s.toml"
    base = ROOT / "examples" / "wig_craft.toml"
    sweep.write_text(f'[sweep]\nbase = "{base}"\nheights = [2.0, 1.0, 0.5]\n[parameters]\n'
                     f'tail_volume = {{ start = 1.2, stop = 2.4, num = {n} }}\n'
                     f'tail.z_m = {{ start = 2.5, stop = 5.5, num = {m} }}\n')
    spec = load_sweep(sweep)
    print(describe())
    print(f"sweep: {spec.n_cases} cases x {len(spec.heights)} heights "
          f"(outputs {', '.join(spec.outputs)})")
    runs = [(f"local pool, {w} worker{'s' if w > 1 else ''}", dict(workers=w))
            for w in (int(x) for x in args.workers.split(","))]
    for label, kw in runs:
        t0 = time.perf_counter()
        r = run_sweep(spec, tmp / label.replace(" ", "_").replace(",", ""), **kw)
        dt = time.perf_counter() - t0
        print(f"{label:28s} {dt:7.2f} s  {r.n_cases / dt:6.2f} cases/s  ({r.n_failed} failed)")
    try:
        import distributed
    except ImportError:
        print("Dask distributed not installed: skipped")
        return
    for threads in (1, 2):
        with distributed.LocalCluster(n_workers=1, threads_per_worker=threads,
                                      processes=False, dashboard_address=None) as cluster, \
                distributed.Client(cluster) as client:
            t0 = time.perf_counter()
            r = run_sweep(spec, tmp / f"dask{threads}", client=client)
            dt = time.perf_counter() - t0
        print(f"{f'Dask in-process, {threads} thread(s)':28s} {dt:7.2f} s  "
              f"{r.n_cases / dt:6.2f} cases/s  ({r.n_failed} failed)")
    print(f"load average after: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    sys.exit(main())
