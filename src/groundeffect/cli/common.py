"""Shared pieces of the command line: options, JSON output, configuration loading."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

if TYPE_CHECKING:  # pragma: no cover
    from groundeffect.aircraft import Aircraft

from groundeffect.errors import InputError

ConfigOption = Annotated[
    Optional[Path],
    typer.Option("--config", help="Aircraft configuration file (.toml, or .avl where supported); "
                                  "default: the paper's aircraft embedded in the package.",
                 show_default=False),
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout.")]
GeometryConfigArgument = Annotated[
    Optional[Path],
    typer.Argument(help="Configuration file with geometry (.toml or .avl; same as --config).",
                   show_default=False),
]
AlphaDegOption = Annotated[
    float,
    typer.Option("--alpha-deg", help="Angle of attack [deg], nose up; the geometry is rotated "
                                     "about the c.g., the freestream stays parallel to the "
                                     "ground."),
]


def emit_json(obj: Any) -> None:
    """Print ``obj`` as one JSON object on stdout."""
    from groundeffect.serialize import to_jsonable

    typer.echo(json.dumps(to_jsonable(obj), allow_nan=False))


def load_config(path: Optional[Path]) -> Aircraft:
    """The aircraft of ``--config`` (or the embedded default)."""
    from groundeffect.config import load_aircraft

    return load_aircraft(path)


def resolve_config(positional: Optional[Path], option: Optional[Path]) -> Optional[Path]:
    """Merge a positional CONFIG argument and ``--config``; both given must agree."""
    from groundeffect.errors import InputError

    if positional is not None and option is not None and Path(positional) != Path(option):
        raise InputError(f"two configuration files given ({positional} and --config {option}); "
                         "give one")
    return positional if positional is not None else option


# --------------------------------------------------------------------------- aircraft commands
SourceOption = Annotated[Optional[str], typer.Option(
    "--source", help="Derivatives from: 'paper' (the configuration's [derivatives] table), "
                     "'vlm' (computed from its geometry at the heights asked for, cached) or "
                     "'panel' (the 3D panel method with thickness; slower); default: the "
                     "file's table if it has one, else the vortex lattice.")]
NoCacheOption = Annotated[bool, typer.Option(
    "--no-cache", help="Recompute the derivatives instead of reading the on-disk cache "
                       "($GROUNDEFFECT_CACHE_DIR, else ~/.cache/groundeffect).")]
ExtrapolateOption = Annotated[bool, typer.Option(
    "--extrapolate", help="Allow heights outside the configuration's [derivatives] table "
                          "(marked 'extrapolated' in the output).")]


def warn(message: str) -> None:
    """One warning line on stderr, ``groundeffect: warning: ...``."""
    import sys

    sys.stderr.write("groundeffect: warning: " + " ".join(str(message).split()) + "\n")
    sys.stderr.flush()


def command_height(aircraft, height: Optional[float], flag: str = "--height") -> float:
    """``height`` if given, else the configuration's ``cruise_z``, else an InputError."""
    from groundeffect.validation import require_finite

    if height is None:
        if aircraft.cruise_z is None:
            raise InputError(f"give {flag} Z (z = H/c_bar), or add cruise_z = Z to the "
                             "configuration's [aircraft] table")
        return float(aircraft.cruise_z)
    require_finite(flag, height, fix="give a height z = H/c_bar > 0")
    if height <= 0:
        raise InputError(f"{flag} {height:g}: a height z = H/c_bar must be > 0")
    return float(height)


def craft_derivatives_for(aircraft, heights, *, source: Optional[str], no_cache: bool,
                          extrapolate: bool, warnings: bool = True):
    """The :class:`~groundeffect.craft.sets.CraftDerivatives` a command needs, with the
    designer's warnings and any extrapolation on stderr."""
    from groundeffect.craft.sets import craft_derivatives
    from groundeffect.craft.checks import designer_warnings

    craft = craft_derivatives(aircraft, heights=heights, source=source,
                              use_cache=not no_cache, extrapolate=extrapolate)
    if craft.extrapolated:
        warn(f"extrapolated outside the derivative table [{craft.file_table.z_min:g}, "
             f"{craft.file_table.z_max:g}] at z = "
             f"{', '.join(f'{z:g}' for z in craft.extrapolated)} (--extrapolate)")
    if warnings:
        for line in designer_warnings(aircraft, craft):
            warn(line)
    return craft


def console():
    """A rich Console for tables: the terminal's width on a TTY; when piped, wide enough that
    no cell is cut ("6.769e..." was printed through a pipe)."""
    import sys

    from rich.console import Console

    return Console() if sys.stdout.isatty() else Console(width=1000, soft_wrap=False)


def parse_heights(text: str) -> list[float]:
    """Parse ``"10,5,2,1,0.5"`` into floats, with a clear error."""
    import math

    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise InputError(f"--heights {text!r} is not a comma-separated list of numbers; write "
                         "e.g. --heights 10,5,2,1,0.5") from None
    if not values:
        raise InputError("--heights is empty; write e.g. --heights 10,5,2,1,0.5")
    for v in values:
        if not math.isfinite(v) or v <= 0:
            raise InputError(f"--heights contains {v:g}; heights z = H/c_bar must be finite "
                             "and > 0")
    return values
