"""Aircraft configuration readers (TOML, AVL) -> :class:`groundeffect.aircraft.Aircraft`.

The paper's aircraft ships as the embedded default (``groundeffect/data/paper_aircraft.toml``);
:func:`load_aircraft` with no path returns it.

The names below load their submodule on first use (PEP 562), so that importing this package
(as every command line module does) costs nothing until a configuration is read.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

#: Public name -> submodule that defines it.
_HOME = {
    "DEFAULT_CONFIG_NAME": "paths",
    "default_config_path": "paths",
    "load_aircraft": "loader",
}

__all__ = ["DEFAULT_CONFIG_NAME", "default_config_path", "load_aircraft"]

if TYPE_CHECKING:  # pragma: no cover
    from groundeffect.config.loader import load_aircraft
    from groundeffect.config.paths import DEFAULT_CONFIG_NAME, default_config_path


def __getattr__(name: str):
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{home}"), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
