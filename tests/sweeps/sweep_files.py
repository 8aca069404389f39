"""Sweep files for the tests, on the example WIG craft (coarse default mesh: ~0.1 s a case)."""

from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def write_sweep(folder: Path, body: str, *, base: Path = EXAMPLES / "wig_craft.toml") -> Path:
    path = folder / "s.toml"
    path.write_text(f'[sweep]\nbase = "{base}"\n' + body)
    return path
