"""Build an aircraft in Python with the dataclasses the configuration loader makes.

The result is the example WIG boat of examples/wig_boat.toml, built without the file; the
script checks that both are the same configuration (they share one derivative cache key) and
prints its height stability at cruise.
"""

import math
from pathlib import Path

import groundeffect as ge
from groundeffect.derivatives.cache import cache_key

wing_af, tail_af = ge.camber_line("NACA 4415"), ge.camber_line("NACA 0012")
anhedral = math.radians(2.0)
wing = ge.LiftingSurface(
    name="wing", n_chord=8, n_span=12,
    sections=(ge.WingSection(y=0.0, chord=2.4, x_le=0.0, camber=wing_af),
              ge.WingSection(y=3.0, chord=1.4, x_le=0.25, z_le=-0.1048, camber=wing_af)),
    controls=(ge.ControlSurface(name="flap", chord_fraction=0.25,
                                deflection=math.radians(15.0), y_start=0.0, y_end=3.0),))
tail = ge.LiftingSurface(
    name="tail", n_chord=4, n_span=6,
    sections=(ge.WingSection(y=0.0, chord=1.1, x_le=4.25, z_le=1.8, camber=tail_af),
              ge.WingSection(y=2.0, chord=0.9, x_le=4.30, z_le=1.8, camber=tail_af)),
    controls=(ge.ControlSurface(name="elevator", chord_fraction=0.35, deflection=0.0,
                                y_start=0.0, y_end=2.0),))
mac, x_mac, _ = wing.mean_aerodynamic_chord()
geometry = ge.AircraftGeometry(surfaces=(wing, tail), S_ref=wing.area(), c_ref=mac,
                               b_ref=wing.span, x_cg=x_mac + 0.30 * mac)
loaded = ge.load_aircraft(Path(__file__).with_name("wig_boat.toml"))
parameters = ge.AircraftParameters(
    name=loaded.parameters.name, wing_loading=774.2, c_bar=1.9439, aspect_ratio=3.158,
    tail_volume=0.70, c_bar_over_i_y=2.5, static_margin=0.10, CL_0=1.404, CD_0=0.30,
    rho=1.225)
boat = ge.Aircraft(parameters=parameters, derivatives=None, geometry=geometry, cruise_z=0.26)

print(f"anhedral {math.degrees(math.atan(0.1048 / 3.0)):.2f} deg (asked {math.degrees(anhedral):g}),"
      f" S = {wing.area():.2f} m^2, c_bar = {mac:.4f} m")
same = cache_key(boat, "vlm") == cache_key(loaded, "vlm")
print("same configuration as examples/wig_boat.toml:", same)
print(f"HS at z = {boat.cruise_z:g}: {ge.height_stability(boat, source='vlm'):+.4f}")
if not same:
    raise SystemExit(1)
