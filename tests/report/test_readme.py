"""The README's promises: two set-up commands, the CI script runs the second verbatim, and the
commands table lists exactly the commands the CLI has."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


def _quick_start_commands() -> list[str]:
    text = README.read_text()
    quick = text[text.index("## Quick start"):text.index("## Commands")]
    return [b.strip() for b in re.findall(r"```bash\n(.*?)```", quick, re.S)]


def test_exactly_two_setup_commands_and_ci_runs_the_test_one_verbatim():
    assert _quick_start_commands() == ["pip install -e . && groundeffect report",
                                       'pip install -e ".[test]" && python -m pytest']
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert _quick_start_commands()[1] in [line.strip() for line in ci]


def test_commands_table_matches_the_cli():
    from groundeffect.cli import app

    text = README.read_text()
    table = text[text.index("| command |"):].split("\n\n", 1)[0]
    listed = set(re.findall(r"`groundeffect ([a-z][a-z-]*)", table))   # tune-flare too
    listed |= set(re.findall(r"/ `([a-z][a-z-]*) ", table))  # "`rootlocus height` / `rootlocus gain`"
    registered = {c.name for c in app.registered_commands} | {
        g.name for g in app.registered_groups}
    missing_in_readme = registered - listed
    assert not missing_in_readme, f"commands not in the README table: {missing_in_readme}"
    not_built = listed - registered
    assert not not_built, f"README lists commands the CLI does not have: {sorted(not_built)}"


def test_relative_links_in_readme_and_docs_resolve():
    files = [README] + sorted((ROOT / "docs").glob("*.md"))
    broken = []
    for f in files:
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", f.read_text()):
            if "://" in target:
                continue
            if not (f.parent / target).exists():
                broken.append(f"{f.relative_to(ROOT)} -> {target}")
    assert not broken, broken


def test_minimal_configuration_in_the_docs_loads(tmp_path):
    from groundeffect.config import load_aircraft

    text = (ROOT / "docs" / "configuration.md").read_text()
    block = re.search(r"## A minimal file\n\n```toml\n(.*?)```", text, re.S).group(1)
    path = tmp_path / "mini.toml"
    path.write_text(block)
    aircraft = load_aircraft(path)
    # the report's flare starts at H0 = t_F V0 sin 3 deg: the table must reach it
    p = aircraft.parameters
    import math

    H0 = 5.0 * p.V_0 * math.sin(math.radians(3.0))
    assert aircraft.derivatives.z_max * p.c_bar > H0
    assert aircraft.derivatives.z_min * p.c_bar < 3.0  # and reach down to touchdown
