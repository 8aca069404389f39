"""``groundeffect report``: flags, JSON, quiet, exit status 2 and no half-written report."""

from __future__ import annotations

import json

import pytest

import groundeffect.pipeline as P
from groundeffect.errors import SolverError


@pytest.fixture
def light_stages(monkeypatch):
    """Only the derivative stage (fast); the full pipeline runs in tests/report."""
    stages = tuple(s for s in P.STAGES if s.name == "derivatives")
    monkeypatch.setattr(P, "STAGES", stages)
    return stages


def test_json_output_and_files(run_cli, tmp_path, light_stages):
    out = tmp_path / "r"
    code, stdout, err = run_cli("report", "--out", str(out), "--json")
    assert code == 0, err
    data = json.loads(stdout)
    assert data["out"] == str(out) and data["report_html"] == str(out / "report.html")
    assert [s["name"] for s in data["stages"]] == ["derivatives"]
    assert (out / "report.html").is_file() and (out / "derivatives.csv").is_file()
    assert data["config"].startswith("embedded default")


def test_quiet_prints_nothing_and_default_prints_summary(run_cli, tmp_path, light_stages):
    code, stdout, err = run_cli("report", "--out", str(tmp_path / "q"), "--quiet")
    assert (code, stdout, err) == (0, "", "")
    code, stdout, err = run_cli("report", "--out", str(tmp_path / "s"))
    assert code == 0 and "derivatives" in stdout and "report.html" in stdout and err == ""


def test_config_positional_and_option_agree(run_cli, tmp_path, light_stages):
    from groundeffect.config import default_config_path

    cfg = str(default_config_path())
    code, stdout, _ = run_cli("report", cfg, "--out", str(tmp_path / "a"), "--json")
    assert code == 0 and json.loads(stdout)["config"] == cfg
    code, _, err = run_cli("report", cfg, "--config", "/other.toml", "--out", str(tmp_path / "b"))
    assert code == 2 and "two configuration files" in err


@pytest.mark.parametrize("args, needle", [
    (("--config", "/nonexistent.toml"), "no such configuration file"),
    (("--out", "{file}"), "is a file"),
    (("--out", "{nonreport}"), "does not hold a groundeffect report"),
])
def test_bad_input_one_line_exit_2(run_cli, tmp_path, light_stages, args, needle):
    f = tmp_path / "f.txt"
    f.write_text("x")
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes").write_text("keep")
    args = [a.format(file=f, nonreport=tmp_path / "mine") for a in args]
    if "--out" not in args:
        args += ["--out", str(tmp_path / "r")]
    code, _, err = run_cli("report", *args)
    assert code == 2 and err.count("\n") == 1 and needle in err, err
    assert (tmp_path / "mine" / "notes").read_text() == "keep"


def test_failing_stage_exit_2_and_no_report(run_cli, tmp_path, monkeypatch, light_stages):
    def run(inputs, done):
        raise SolverError("trim not found at z = 0.3; raise the height")
    monkeypatch.setattr(P, "STAGES", light_stages + (P.Stage("boom", "boom", run),))
    out = tmp_path / "r"
    code, stdout, err = run_cli("report", "--out", str(out))
    assert code == 2 and err.count("\n") == 1
    assert "report stage 'boom' failed: trim not found" in err
    assert list(tmp_path.iterdir()) == []


def test_rich_progress_reports_each_stage(light_stages):
    import io

    from rich.console import Console

    from groundeffect.cli.report import _RichProgress

    buf = io.StringIO()
    console = Console(file=buf, force_terminal=True, width=120)
    with _RichProgress(console) as progress:
        result = P.run_pipeline(P.make_inputs(None), progress=progress)
    text = buf.getvalue()
    for r in result.records:
        assert f"{r.name} (" in text and r.summary[:30] in text


def test_progress_sink_sees_every_stage_in_order(light_stages):
    events = []

    class Sink:
        def stage_started(self, stage, index, total):
            events.append(("start", stage.name, index, total))

        def stage_finished(self, record):
            events.append(("done", record.name, record.status))

    P.run_pipeline(P.make_inputs(None), progress=Sink())
    assert events == [("start", "derivatives", 0, 1), ("done", "derivatives", "ran")]


@pytest.mark.parametrize("value, needle", [("1,x", "--heights"), ("5", "at least 2 heights"),
                                           ("2,-1", "z = H/c_bar = -1 is outside")])
def test_bad_heights_exit_2(run_cli, tmp_path, light_stages, value, needle):
    code, _, err = run_cli("report", "--heights", value, "--out", str(tmp_path / "r"))
    assert code == 2 and err.count("\n") == 1 and needle in err, err
    assert not (tmp_path / "r").exists()
