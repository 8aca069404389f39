"""Ground clearance of a trimmed configuration: the lowest valid height comes from the geometry.

At the trim attitude (alpha and every control at its trimmed deflection) the lowest point of
any surface (a panel corner of the deflected lattice, flaps and elevator included) must clear
the ground by a margin, :data:`CLEARANCE_MARGIN` times the reference chord. Below it the
lattice's panels sit nearer their ground images than the lattice resolves and the derivatives
turn to garbage with no error (issue 12: C_Lalpha = -2.7 and HS = -74.7 with the trailing edge
1 cm above the water). A height whose trim leaves less is refused (GeometryError, exit 2) with
the clearance found, the margin and an estimate of the lowest valid height; one within
:data:`CLEARANCE_WARNING_FACTOR` times the margin is accepted with a warning.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from groundeffect.errors import GeometryError

#: Smallest clearance of the lowest surface point at the trim attitude [fraction of c_ref].
CLEARANCE_MARGIN = 0.05

#: A clearance below this factor times the margin is accepted with a warning.
CLEARANCE_WARNING_FACTOR = 2.0


@dataclass(frozen=True)
class Clearance:
    """The lowest point of a trimmed configuration above the ground.

    ``clearance_m`` [m]: its height above the ground; ``point_m`` (x, y, z) [m] ground frame;
    ``surface``: the surface it belongs to; ``height_m`` [m]: H of the trim; ``alpha`` [rad];
    ``c_ref`` [m]; ``margin_m`` [m] = CLEARANCE_MARGIN * c_ref.
    """

    clearance_m: float
    point_m: tuple[float, float, float]
    surface: str
    height_m: float
    alpha: float
    c_ref: float
    margin_m: float

    @property
    def z(self) -> float:
        """z = H / c_ref of the trim [-]."""
        return self.height_m / self.c_ref

    @property
    def ok(self) -> bool:
        return self.clearance_m >= self.margin_m

    @property
    def near_limit(self) -> bool:
        return self.clearance_m < CLEARANCE_WARNING_FACTOR * self.margin_m

    @property
    def lowest_valid_z(self) -> float:
        """First-order estimate of the lowest valid height [-]: the height where the lowest
        point would sit at the margin with the attitude held (H moves every point alike)."""
        return self.z + (self.margin_m - self.clearance_m) / self.c_ref

    def lowest_valid_z_between(self, other: "Clearance") -> float:
        """The lowest valid height [-] interpolated linearly in clearance between this trim
        and ``other`` (another height of the same craft: the attitude change included)."""
        if other.z == self.z or other.clearance_m == self.clearance_m:
            return self.lowest_valid_z
        f = (self.margin_m - self.clearance_m) / (other.clearance_m - self.clearance_m)
        return self.z + f * (other.z - self.z)

    def describe(self) -> str:
        return (f"at z = {self.z:.4g} (H = {self.height_m:.4g} m, trim alpha = "
                f"{np.degrees(self.alpha):.2f} deg) the lowest point of {self.surface!r} is "
                f"{self.clearance_m:.3f} m above the ground (x = {self.point_m[0]:.3f} m, y = "
                f"{self.point_m[1]:.3f} m)")

    def as_dict(self) -> dict:
        return {"z": self.z, "H_m": self.height_m, "alpha_deg": float(np.degrees(self.alpha)),
                "clearance_m": self.clearance_m, "margin_m": self.margin_m,
                "surface": self.surface, "point_m": list(self.point_m),
                "lowest_valid_z": self.lowest_valid_z}


def trim_clearance(trim, c_ref: float, *, margin: float = CLEARANCE_MARGIN) -> Clearance:
    """The :class:`Clearance` of a ground-effect :class:`~groundeffect.derivatives.trim.TrimPoint`
    (reference chord ``c_ref`` [m]; ``margin`` a fraction of it)."""
    from groundeffect.aero3d.placement import place_lattice

    if trim.H is None:
        raise GeometryError("clearance needs a height; this trim point is in free air")
    if not hasattr(trim.solution, "lattice"):  # the panel method: its placed thick mesh
        placed_panels = trim.solution.system
        v = placed_panels.vertices
        k = int(np.argmin(v[:, 2]))
        q = int(np.flatnonzero((placed_panels.mesh.quads == k).any(axis=1))[0])
        surface = placed_panels.mesh.surface_names[placed_panels.mesh.surface_index[q]]
        p = v[k]
        return Clearance(clearance_m=float(p[2]), point_m=(float(p[0]), float(p[1]),
                                                            float(p[2])),
                         surface=str(surface), height_m=float(trim.H),
                         alpha=float(trim.alpha), c_ref=float(c_ref),
                         margin_m=float(margin * c_ref))
    lat = trim.solution.lattice
    defl = lat.deflection_vector(trim.solution.control_deflections)
    placed = place_lattice(trim.geometry, lat, alpha=trim.alpha, H=trim.H,
                           deflections=defl)
    corners = placed.to_ground(lat.deflected_corners(defl))  # (N, 4, 3)
    flat = corners.reshape(-1, 3)
    k = int(np.argmin(flat[:, 2]))
    surface = lat.surface_names[lat.surface_index[k // corners.shape[1]]]
    p = flat[k]
    return Clearance(clearance_m=float(p[2]), point_m=(float(p[0]), float(p[1]), float(p[2])),
                     surface=str(surface), height_m=float(trim.H), alpha=float(trim.alpha),
                     c_ref=float(c_ref), margin_m=float(margin * c_ref))


def check_clearance(clearance: Clearance, above: Clearance | None = None) -> Clearance:
    """``clearance`` if it meets the margin, else GeometryError naming it and the fix (the
    lowest valid height interpolated from ``above``, a trim higher up, when given)."""
    if not clearance.ok:
        z_low = (clearance.lowest_valid_z if above is None
                 else clearance.lowest_valid_z_between(above))
        raise GeometryError(
            f"height z = {clearance.z:.4g} is below the lowest valid height: "
            f"{clearance.describe()}, less than the margin {clearance.margin_m:.3f} m "
            f"({CLEARANCE_MARGIN:g} c_bar) the vortex lattice needs; the lowest valid height is "
            f"about z = {z_low:.3g}: give heights above it")
    return clearance
