"""3D vortex-lattice method with ground images (paper Fig. 4).

``solve_vlm(geometry, alpha=, H=, q_hat=, control_deflections=) -> VLMSolution``; for many
right-hand sides on one geometry, ``assemble_vlm`` then ``solve_assembled`` /
``solve_assembled_cases``. Kernels in :mod:`groundeffect.aero3d.kernels`, the lattice in
:mod:`groundeffect.geometry.lattice`. See docs/vlm_solver.md.
"""

from groundeffect.aero3d.solver import (VLMSolution, VLMSystem, assemble_vlm, solve_assembled,
                                        solve_assembled_cases, solve_vlm)

__all__ = ["VLMSolution", "VLMSystem", "assemble_vlm", "solve_assembled",
           "solve_assembled_cases", "solve_vlm"]
