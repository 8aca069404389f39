"""Where the embedded default configuration lives (standard library only, so that
``groundeffect config show`` starts without numpy)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

#: File name of the paper's aircraft inside ``groundeffect/data``.
DEFAULT_CONFIG_NAME = "paper_aircraft.toml"


def default_config_path() -> Path:
    """Path of the embedded default configuration (the paper's aircraft)."""
    return Path(str(resources.files("groundeffect") / "data" / DEFAULT_CONFIG_NAME))
