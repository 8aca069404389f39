"""Apply one case's parameter values to the base configuration (a parsed TOML mapping).

Two design parameters reshape the geometry; every other name is a dotted path to a number in
the base file (``tail.z_m``, ``geometry.h_cg``, ``trim.CL_0``, ``wing.flaps.0.deflection_deg``):

- ``aspect_ratio`` [-]: the wing's span is stretched (every ``[wing] sections`` ``y_m`` scaled by
  the ratio of the new to the base aspect ratio; chords, sweep and the tail are kept), so the
  wing area and span change and c_bar does not; ``[aircraft] aspect_ratio`` and, when given,
  ``[geometry] S_ref_m2`` / ``b_ref_m`` follow. The wing loading is kept (the mass scales with
  the area).
- ``tail_volume`` [-]: S_t l_t / (S c_bar) reached by moving the tail (``[tail] x_m``) fore or
  aft, with l_t from the wing's to the tail's mean quarter-chord point; ``[aircraft]
  tail_volume`` follows.

Geometry parameters are applied first (aspect ratio, then tail volume: the tail volume is
computed on the stretched wing), then the dotted paths in the order given.
"""

from __future__ import annotations

import copy
import math
from typing import Any, Mapping

from groundeffect.errors import ConfigError

DESIGN_PARAMETERS = ("aspect_ratio", "tail_volume")


def _walk(data: Any, dotted: str, *, where: str):
    """(container, key) of the number at ``dotted`` in ``data``."""
    parts = dotted.split(".")
    node = data
    for i, part in enumerate(parts[:-1]):
        node = _child(node, part, where=where, dotted=".".join(parts[:i + 1]))
    last = parts[-1]
    _child(node, last, where=where, dotted=dotted)
    return node, (int(last) if isinstance(node, list) else last)


def _child(node: Any, part: str, *, where: str, dotted: str):
    if isinstance(node, dict):
        if part not in node:
            raise ConfigError(f"{where}: the base configuration has no key {dotted!r}; name a "
                              "key it gives (e.g. tail.z_m, geometry.h_cg, trim.CL_0) or one of "
                              f"{', '.join(DESIGN_PARAMETERS)}")
        return node[part]
    if isinstance(node, list):
        if not part.isdigit() or int(part) >= len(node):
            raise ConfigError(f"{where}: {dotted!r}: index {part!r} is not in a list of "
                              f"{len(node)} (indices start at 0)")
        return node[int(part)]
    raise ConfigError(f"{where}: {dotted!r} goes through a value, not a table")


def check_parameter(base: Mapping[str, Any], name: str, *, where: str) -> None:
    """Refuse a parameter the base configuration cannot take (missing key, not a number)."""
    if name == "aspect_ratio":
        if not isinstance(base.get("wing"), dict) or "sections" not in base["wing"]:
            raise ConfigError(f"{where}: aspect_ratio needs a [wing] with sections in the base "
                              "configuration")
        return
    if name == "tail_volume":
        if not isinstance(base.get("tail"), dict) or "x_m" not in base["tail"]:
            raise ConfigError(f"{where}: tail_volume moves [tail] x_m, which the base "
                              "configuration must give")
        return
    node, key = _walk(base, name, where=where)
    value = node[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where}: {name!r} is {value!r} in the base configuration, not a "
                          "number")


def _set_aspect_ratio(data: dict, target: float, *, where: str) -> None:
    from groundeffect.config.loader import parse_aircraft

    if not target > 0:
        raise ConfigError(f"{where}: aspect_ratio = {target:g} must be > 0")
    wing = parse_aircraft(data).geometry.wing
    k = target / (wing.span ** 2 / wing.area())
    for section in data["wing"]["sections"]:
        section["y_m"] = section["y_m"] * k
    data.setdefault("aircraft", {})["aspect_ratio"] = target
    ref = data.get("geometry", {})
    if "S_ref_m2" in ref:
        ref["S_ref_m2"] = ref["S_ref_m2"] * k
    if "b_ref_m" in ref:
        ref["b_ref_m"] = ref["b_ref_m"] * k


def _set_tail_volume(data: dict, target: float, *, where: str) -> None:
    from groundeffect.config.avl import tail_volume
    from groundeffect.config.loader import parse_aircraft

    geometry = parse_aircraft(data).geometry
    tails = geometry.tails
    if not tails:
        raise ConfigError(f"{where}: tail_volume needs a tail in the base configuration")
    current = tail_volume(geometry)
    S_t = sum(t.area() for t in tails)
    shift = (target - current) * geometry.S_ref * geometry.c_ref / S_t
    data["tail"]["x_m"] = data["tail"]["x_m"] + shift
    data.setdefault("aircraft", {})["tail_volume"] = target


def apply_values(base: Mapping[str, Any], values: Mapping[str, float]) -> dict:
    """A deep copy of ``base`` with ``values`` applied (module docstring)."""
    data = copy.deepcopy(dict(base))
    where = "sweep case"
    for name in DESIGN_PARAMETERS:
        if name in values:
            v = float(values[name])
            if not math.isfinite(v):
                raise ConfigError(f"{where}: {name} = {v} must be finite")
            (_set_aspect_ratio if name == "aspect_ratio" else _set_tail_volume)(
                data, v, where=where)
    for name, v in values.items():
        if name in DESIGN_PARAMETERS:
            continue
        node, key = _walk(data, name, where=where)
        node[key] = float(v)
    return data
