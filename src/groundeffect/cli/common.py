"""Shared pieces of the command line: options, JSON output, configuration loading."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

if TYPE_CHECKING:  # pragma: no cover
    from groundeffect.aircraft import Aircraft

ConfigOption = Annotated[
    Optional[Path],
    typer.Option("--config", help="Aircraft configuration file (.toml, or .avl where supported); "
                                  "default: the paper's aircraft embedded in the package.",
                 show_default=False),
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout.")]


def emit_json(obj: Any) -> None:
    """Print ``obj`` as one JSON object on stdout."""
    from groundeffect.serialize import to_jsonable

    typer.echo(json.dumps(to_jsonable(obj), allow_nan=False))


def load_config(path: Optional[Path]) -> Aircraft:
    """The aircraft of ``--config`` (or the embedded default)."""
    from groundeffect.config import load_aircraft

    return load_aircraft(path)


def number_flag(flag: str, value, bound, *, fix: str = ""):
    """A flag's number through the one number parser (the loaders' too): finite, within
    ``bound`` (:mod:`groundeffect.limits`); ``None`` passes (an omitted option)."""
    from groundeffect.inputs import parse_number

    return None if value is None else parse_number(value, flag, bound, fix=fix)


def output_path(flag: str, path: Optional[Path], *, folder: bool,
                suffixes: tuple[str, ...] = ()) -> Optional[Path]:
    """Check an output path (``--out``, ``--plot``, ``--vtk``) before any work; ``None``
    passes. See :func:`groundeffect.files.check_output_path`."""
    from groundeffect.files import check_output_path

    return None if path is None else check_output_path(path, flag=flag, folder=folder,
                                                       suffixes=suffixes)


def require_finite_results(what: str, values: dict[str, Any]) -> None:
    """Refuse to print a result holding NaN or infinity: a :class:`SolverError` naming the
    first such value (the inputs drove the method outside its range)."""
    import math

    from groundeffect.errors import SolverError

    for key, v in values.items():
        if isinstance(v, (int, float)):  # Python numbers: no numpy (``hs`` starts without it)
            finite = math.isfinite(v)
        else:
            import numpy as np

            try:
                arr = np.asarray(v, dtype=complex)
            except (TypeError, ValueError):
                continue
            finite = not arr.size or bool(np.all(np.isfinite(arr)))
        if not finite:
            raise SolverError(f"{what}: {key} is not finite (the inputs drive the method outside "
                              "its range); give values nearer those of an aircraft")


def resolve_config(positional: Optional[Path], option: Optional[Path]) -> Optional[Path]:
    """Merge a positional CONFIG argument and ``--config``; both given must agree."""
    from groundeffect.errors import InputError

    if positional is not None and option is not None and Path(positional) != Path(option):
        raise InputError(f"two configuration files given ({positional} and --config {option}); "
                         "give one")
    return positional if positional is not None else option
