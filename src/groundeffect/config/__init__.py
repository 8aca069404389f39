"""Aircraft configuration readers (TOML, AVL) -> :class:`groundeffect.aircraft.Aircraft`.

The paper's aircraft ships as the embedded default (``groundeffect/data/paper_aircraft.toml``);
:func:`load_aircraft` with no path returns it.
"""

from groundeffect.config.loader import DEFAULT_CONFIG_NAME, default_config_path, load_aircraft

__all__ = ["DEFAULT_CONFIG_NAME", "default_config_path", "load_aircraft"]
