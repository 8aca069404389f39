"""`groundeffect sweep`: files written, JSON keys, failures counted, bad input exit 2."""

import json

import pytest

from groundeffect.cli import main
from sweep_files import write_sweep


def run(args, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(args)
    out, err = capsys.readouterr()
    return exit_.value.code, out, err


def test_sweep_writes_results_and_maps_and_says_how_many_failed(tmp_path, capsys):
    sweep = write_sweep(tmp_path, 'heights = [2.0, 0.5]\n[parameters]\n'
                                  'tail_volume = [1.5, 2.5]\ntail.z_m = [-3.0, 4.0]\n')
    code, out, err = run(["sweep", str(sweep), "--out", str(tmp_path / "o"), "--json"], capsys)
    assert code == 0, err
    doc = json.loads(out)
    assert (doc["n_cases"], doc["n_failed"], doc["n_computed"]) == (4, 2, 4)
    names = sorted(p.name for p in (tmp_path / "o").iterdir())
    assert names == ["parts", "sweep.json", "sweep.parquet", "sweep_maps.png", "sweep_maps.svg"]
    assert err == ""
    code, out, _ = run(["sweep", str(sweep), "--out", str(tmp_path / "o")], capsys)
    assert code == 0
    assert "4 cases, 2 finished, 2 failed (0 computed now, 4 resumed)" in out
    assert "first failure" in out and "ground" in out


@pytest.mark.parametrize("args, words", [
    (["--workers", "0"], "--workers"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "drop --workers"),
    (["--scheduler", "tcp://127.0.0.1:1"], "cannot connect"),
])
def test_bad_options_exit_2_with_one_line_and_write_nothing(tmp_path, capsys, args, words):
    sweep = write_sweep(tmp_path, '[parameters]\ntail_volume = [1.5]\n')
    out_dir = tmp_path / "o"
    code, out, err = run(["sweep", str(sweep), "--out", str(out_dir), *args], capsys)
    assert code == 2
    assert words in err and err.count("\n") == 1
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_missing_sweep_file_and_out_that_is_a_file(tmp_path, capsys):
    code, _, err = run(["sweep", str(tmp_path / "none.toml")], capsys)
    assert code == 2 and "no such sweep file" in err
    sweep = write_sweep(tmp_path, '[parameters]\ntail_volume = [1.5]\n')
    f = tmp_path / "file"
    f.write_text("x")
    code, _, err = run(["sweep", str(sweep), "--out", str(f)], capsys)
    assert code == 2 and "is a file" in err
    assert f.read_text() == "x"
