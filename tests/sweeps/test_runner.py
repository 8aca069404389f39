"""Running sweeps: the same rows in process, in a local pool and on Dask; a killed sweep
resumes with only the missing cases; a failing case is one row and the sweep goes on."""

import json
import math
import os
import subprocess
import sys
import textwrap

import pytest

from groundeffect.errors import InputError
from groundeffect.sweeps.runner import run_sweep
from groundeffect.sweeps.spec import load_sweep

from sweep_files import write_sweep


def _key(rows):
    return sorted(rows, key=lambda r: (r["case_index"], -r["z"]))


def _same(a, b):
    """Row lists equal to the last bit (NaN equal to NaN)."""
    assert len(a) == len(b)
    for ra, rb in zip(_key(a), _key(b)):
        assert ra.keys() == rb.keys()
        for k in ra:
            va, vb = ra[k], rb[k]
            if isinstance(va, float) and math.isnan(va):
                assert isinstance(vb, float) and math.isnan(vb), k
            else:
                assert va == vb, (k, va, vb)


def test_local_pool_and_dask_give_identical_rows(small_sweep, tmp_path):
    distributed = pytest.importorskip("distributed", reason="Dask distributed not installed")
    spec = load_sweep(small_sweep)
    serial = run_sweep(spec, tmp_path / "serial", workers=1)
    pool = run_sweep(spec, tmp_path / "pool", workers=2)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        dask = run_sweep(spec, tmp_path / "dask", client=client)
    assert serial.n_cases == 4 and serial.n_failed == 0
    assert len(serial.rows) == 4 * 3
    assert all(math.isfinite(r["HS"]) for r in serial.rows)
    _same(list(serial.rows), list(pool.rows))
    _same(list(serial.rows), list(dask.rows))
    # and the file on disk holds the same rows
    import pyarrow.parquet as pq

    _same(pq.read_table(dask.file).to_pylist(), list(serial.rows))


def test_a_killed_sweep_recomputes_only_the_missing_cases(small_sweep, tmp_path):
    out = tmp_path / "out"
    # A child process runs the sweep and kills itself (SIGKILL: no clean-up) after 2 cases.
    child = textwrap.dedent(f"""
        import os, signal
        from groundeffect.sweeps.runner import run_sweep
        from groundeffect.sweeps.spec import load_sweep
        def progress(p):
            if p.done == 2:
                os.kill(os.getpid(), signal.SIGKILL)
        run_sweep(load_sweep({str(small_sweep)!r}), {str(out)!r}, progress=progress,
                  flush_seconds=0.0)
    """)
    proc = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == -9, proc.stderr
    assert not (out / "sweep.parquet").exists()
    parts = sorted((out / "parts").iterdir())
    assert len(parts) == 2  # one part per finished case (flush_seconds=0), each whole
    resumed = run_sweep(load_sweep(small_sweep), out)
    assert (resumed.n_cases, resumed.n_resumed, resumed.n_computed) == (4, 2, 2)
    fresh = run_sweep(load_sweep(small_sweep), tmp_path / "fresh")
    _same(list(resumed.rows), list(fresh.rows))
    again = run_sweep(load_sweep(small_sweep), out)
    assert (again.n_resumed, again.n_computed) == (4, 0)


def test_a_failing_case_is_one_row_and_the_sweep_goes_on(tmp_path):
    # a tail 3 m below the wing is under the ground at z = 0.5 (H = 1.5 m)
    spec = load_sweep(write_sweep(tmp_path, 'heights = [2.0, 0.5]\n'
                                            '[parameters]\ntail.z_m = [-3.0, 2.5]\n'))
    result = run_sweep(spec, tmp_path / "out")
    assert result.n_failed == 1 and result.n_cases == 2
    bad = [r for r in result.rows if r["error"]]
    assert len(bad) == 1 and bad[0]["tail.z_m"] == -3.0
    assert "ground" in bad[0]["error"] and math.isnan(bad[0]["z"])
    assert len([r for r in result.rows if not r["error"]]) == 2  # the good case's 2 heights


def test_a_folder_of_another_sweep_or_other_files_is_refused(small_sweep, tmp_path):
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="holds other files"):
        run_sweep(load_sweep(small_sweep), other)
    done = tmp_path / "done"
    (tmp_path / "two").mkdir()
    run_sweep(load_sweep(write_sweep(tmp_path / "two", 'heights = [2.0, 1.0]\n[parameters]\n'
                                               'tail_volume = [1.5]\n')), done)
    with pytest.raises(InputError, match="different sweep"):
        run_sweep(load_sweep(small_sweep), done)
    assert sorted(p.name for p in other.iterdir()) == ["notes.txt"]


def test_csv_when_asked_gives_the_same_rows(small_sweep, tmp_path):
    spec = load_sweep(small_sweep)
    a = run_sweep(spec, tmp_path / "a", fmt="csv")
    b = run_sweep(spec, tmp_path / "b")
    assert a.file.suffix == ".csv"
    _same(list(a.rows), list(b.rows))
    resumed = run_sweep(spec, tmp_path / "a", fmt="csv")  # read back from the CSV parts
    _same(list(resumed.rows), list(b.rows))
    meta = json.loads((tmp_path / "a" / "sweep.json").read_text())
    assert meta["n_cases"] == 4 and meta["finished"] is True


@pytest.mark.parametrize("workers", [0, -1, 10**6, True])
def test_bad_worker_counts_are_refused(small_sweep, tmp_path, workers):
    with pytest.raises(InputError, match="--workers"):
        run_sweep(load_sweep(small_sweep), tmp_path / "x", workers=workers)
    assert not (tmp_path / "x").exists()
