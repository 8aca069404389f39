"""Shared pieces of the command line: options, JSON output, configuration loading."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from groundeffect.aircraft import Aircraft
from groundeffect.config import load_aircraft
from groundeffect.serialize import to_jsonable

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
    typer.echo(json.dumps(to_jsonable(obj), allow_nan=False))


def load_config(path: Optional[Path]) -> Aircraft:
    """The aircraft of ``--config`` (or the embedded default)."""
    return load_aircraft(path)


def resolve_config(positional: Optional[Path], option: Optional[Path]) -> Optional[Path]:
    """Merge a positional CONFIG argument and ``--config``; both given must agree."""
    from groundeffect.errors import InputError

    if positional is not None and option is not None and Path(positional) != Path(option):
        raise InputError(f"two configuration files given ({positional} and --config {option}); "
                         "give one")
    return positional if positional is not None else option
