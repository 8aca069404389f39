"""Command ``flare``: the nonlinear flare simulation (paper Figs. 8-10)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Optional

import typer

from groundeffect.cli import app
from groundeffect.cli.common import (ConfigOption, JsonOption, NoCacheOption,
                                     craft_derivatives_for, emit_json, load_config)
from groundeffect.errors import InputError


def _check(flag: str, value: float, *, low: float, strict: bool, unit: str, example: str) -> float:
    """Flag values: finite and above ``low`` (strictly if ``strict``)."""
    if not math.isfinite(value):
        raise InputError(f"{flag} must be a finite number, got {value}; give e.g. {flag} {example}")
    if (value <= low) if strict else (value < low):
        rel = ">" if strict else ">="
        raise InputError(f"{flag} must be {rel} {low:g}{unit}, got {value:g}; give e.g. "
                         f"{flag} {example}")
    return value


def _touchdown_json(td, *, pitch_deg: float) -> dict:
    return {"touchdown_time_s": td.time, "touchdown_distance_m": td.distance,
            "sink_rate_m_s": td.sink_rate, "pitch_deg": pitch_deg}


def _law_help() -> str:
    from groundeffect.flare.names import LAW_NAMES  # runs at import: no numpy here

    return "Flare law: " + "; ".join(f"'{k}': {v}" for k, v in LAW_NAMES.items()) + "."


def parse_law_params(items: Optional[list[str]]) -> dict[str, float]:
    """``--law-param NAME=VALUE`` items as a dict of finite numbers."""
    out: dict[str, float] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        try:
            v = float(value) if sep else float("nan")
        except ValueError:
            v = float("nan")
        if not sep or not name.strip() or not math.isfinite(v):
            raise InputError(f"--law-param {item!r} must be NAME=VALUE with a finite number, "
                             "e.g. --law-param V_R=0.05")
        out[name.strip()] = v
    return out


def build_law(name: str, params: dict[str, float], *, parameters, model):
    """The law ``name`` with ``params`` on its design model (heavy imports inside)."""
    from groundeffect.flare.laws import make_law

    return make_law(name, parameters=parameters, model=model, **params)


def _history_csv(history) -> str:
    header = ",".join(f"{name}_{unit.replace('/', '_per_').replace('^', '')}"
                      if unit != "-" else name for name, unit in history.COLUMNS)
    rows = [",".join(f"{v:.10g}" for v in row) for row in history.as_array()]
    return header + "\n" + "\n".join(rows) + "\n"


@app.command("flare")
def flare_command(
    config: ConfigOption = None,
    law: Annotated[str, typer.Option("--law", help=_law_help())] = "paper",
    law_param: Annotated[Optional[list[str]], typer.Option(
        "--law-param", help="A tunable parameter of the law, NAME=VALUE (repeat), e.g. "
                            "--law-param k_H=0.4; 'groundeffect tune-flare --law NAME --json' "
                            "prints tuned ones.", show_default=False)] = None,
    gain: Annotated[float, typer.Option("--gain", help="Controller gain V_R [rad/s^2 per m] of "
                                                       "Eq. 11 (>= 0; the paper law).")] = 0.03,
    Tv: Annotated[float, typer.Option("--Tv", help="Lead time constant T_v [s] of Eq. 11 "
                                                   "(>= 0; the paper law).")] = 2.0,
    no_ground_effect: Annotated[bool, typer.Option(
        "--no-ground-effect", help="Use the z_max derivatives at every height, height "
                                   "derivatives zero (paper Fig. 8).")] = False,
    glide_deg: Annotated[float, typer.Option(
        "--glide-deg", help="Descent angle of the entry glide [deg], positive down.")] = 3.0,
    touchdown_height: Annotated[float, typer.Option(
        "--touchdown-height", help="Height of the wing at touchdown [m].")] = 3.0,
    entry_height: Annotated[Optional[float], typer.Option(
        "--entry-height", help="Flare entry height [m]; default: where the ideal exponential is "
                               "tangent to the glide, t_F V0 sin(glide).",
        show_default=False)] = None,
    constant_thrust: Annotated[bool, typer.Option(
        "--constant-thrust", help="Hold the entry thrust instead of the ideal autothrottle.")]
        = False,
    t_max: Annotated[float, typer.Option("--t-max", help="End of the run without touchdown "
                                                         "[s].")] = 60.0,
    source: Annotated[Optional[str], typer.Option(
        "--source", help="Derivative table: 'paper' (the configuration's table) or 'vlm'; "
                         "default: the file's table if it has one.", show_default=False)] = None,
    no_cache: NoCacheOption = False,
    out: Annotated[Optional[Path], typer.Option(
        "--out", help="Folder for flare_history.csv and flare.png/.svg (created if missing).",
        show_default=False)] = None,
    json: JsonOption = False,
) -> None:
    """Simulate the flare with a flare law (default the paper's two-term controller, Eqs.
    10-11, A1-A4) to touchdown."""
    from groundeffect.craft.sets import default_source, sweep_heights
    from groundeffect.derivatives.sources import derivative_table
    from groundeffect.dynamics.coefficients import build_coefficient_model
    from groundeffect.flare.law import LAW_NAMES
    from groundeffect.simulation.flare import FlareInputs, simulate_flare

    if law not in LAW_NAMES:
        raise InputError(f"--law {law!r} is unknown; use one of {', '.join(LAW_NAMES)}")
    params = parse_law_params(law_param)

    _check("--gain", gain, low=0.0, strict=False, unit=" rad/s^2/m", example="0.03")
    _check("--Tv", Tv, low=0.0, strict=False, unit=" s", example="2")
    _check("--glide-deg", glide_deg, low=0.0, strict=True, unit=" deg", example="3")
    if glide_deg > 30.0:
        raise InputError(f"--glide-deg must be <= 30 deg, got {glide_deg:g}; give e.g. "
                         "--glide-deg 3")
    _check("--touchdown-height", touchdown_height, low=0.0, strict=True, unit=" m", example="3")
    _check("--t-max", t_max, low=0.0, strict=True, unit=" s", example="60")
    if entry_height is not None:
        _check("--entry-height", entry_height, low=0.0, strict=True, unit=" m", example="17")

    aircraft = load_config(config)
    if (source or default_source(aircraft)) == "paper":
        table, _ = derivative_table(aircraft, source=source)
    else:  # computed at the sweep heights down to the cruise height (or 0.5), cached
        z_low = aircraft.cruise_z if aircraft.cruise_z is not None else 0.5
        table = craft_derivatives_for(aircraft, sweep_heights(10.0, z_low), source=source,
                                      no_cache=no_cache, extrapolate=False).table
    model = build_coefficient_model(table, ground_effect=not no_ground_effect)
    if law == "paper":
        params = {"V_R": gain, "T_v": Tv, **params}
    flare_law = build_law(law, params, parameters=aircraft.parameters, model=model)
    inputs = FlareInputs(parameters=aircraft.parameters, model=model,
                         law=flare_law, glide_angle=math.radians(glide_deg),
                         entry_height=entry_height, touchdown_height=touchdown_height,
                         throttle="constant" if constant_thrust else "auto", t_max=t_max)
    result = simulate_flare(inputs)

    files: list[str] = []
    if out is not None:
        from groundeffect.files import write_text
        from groundeffect.report.figures_flare import plot_fig8, plot_fig9, save_png_svg

        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"--out {out}: cannot create the folder ({exc.strerror}); choose "
                             "another path") from None
        files.append(str(write_text(out / "flare_history.csv", _history_csv(result.history))))
        fig = (plot_fig8 if no_ground_effect else plot_fig9)(result)
        try:
            files += [str(p) for p in save_png_svg(fig, out / "flare")]
        finally:
            import matplotlib.pyplot as plt

            plt.close(fig)

    td, ideal = result.touchdown, result.ideal.touchdown
    if json:
        emit_json({**_touchdown_json(td, pitch_deg=math.degrees(td.pitch)),
                   "ideal": _touchdown_json(ideal, pitch_deg=math.degrees(ideal.pitch)),
                   "status": result.status, "message": result.message,
                   "law": law, "law_parameters": flare_law.tunable(),
                   "gain": gain if law == "paper" else None,
                   "Tv": Tv if law == "paper" else None,
                   "V_R_rad_s2_per_m": gain if law == "paper" else None,
                   "T_v_s": Tv if law == "paper" else None,
                   "ground_effect": not no_ground_effect,
                   "glide_deg": glide_deg, "entry_height_m": inputs.H0,
                   "touchdown_height_m": touchdown_height, "throttle": inputs.throttle,
                   "files": files})
        return
    if law == "paper":
        law_text = f"V_R = {flare_law.V_R:g} rad/s^2/m, T_v = {flare_law.T_v:g} s"
    else:
        law_text = f"{law} law (" + ", ".join(f"{k} = {v:.4g}"
                                              for k, v in flare_law.tunable().items()) + ")"
    typer.echo(f"flare {'with' if model.ground_effect else 'without'} ground effect, "
               f"{law_text}, entry H0 = {inputs.H0:.2f} m on a {glide_deg:g} deg glide")
    typer.echo(f"status: {result.status}: {result.message}")
    typer.echo(f"{'':12s}{'time [s]':>10s}{'distance [m]':>14s}{'V_S [m/s]':>11s}"
               f"{'pitch [deg]':>13s}")
    for name, v in (("controlled", td), ("ideal", ideal)):
        typer.echo(f"{name:12s}{v.time:10.3f}{v.distance:14.1f}{v.sink_rate:11.3f}"
                   f"{math.degrees(v.pitch):13.2f}")
    for f in files:
        typer.echo(f"wrote {f}")
