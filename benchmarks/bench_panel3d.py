"""3D panel method performance: compiled kernel assembly, the halving by left-right symmetry,
the cost of the ground images, a 4,000-panel half model in ground effect as a whole process,
the time split against flop counts, the 5-height derivative table, and the memory and time
scaling with panel count (with the largest mesh that fits in 24 GiB).

    python benchmarks/bench_panel3d.py [--quick] [--json]

Mesh: rectangular wing AR 6, chord 1 m, NACA 0012, ``n_chord`` panels per side of the section
and ``n_span`` per half span (cosine / half-cosine), closed tip; "panels" counts the half model
(the unknowns). Timings: best of a few runs after a warm-up (numba kernels load from their
cache). The machine is shared: the load average is printed beside the timings.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
import tracemalloc

import numpy as np

from bench_vlm import best  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

ALPHA = np.radians(4.0)
GiB = 1024 ** 3


def machine() -> dict:
    import numba

    cpu = platform.processor()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    blas = None
    try:
        from threadpoolctl import threadpool_info

        blas = [(i.get("internal_api"), i.get("num_threads")) for i in threadpool_info()]
    except ImportError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "numba_threads": numba.get_num_threads(),
            "blas_threads": blas, "load_average": os.getloadavg()}


def wing(n_span: int):
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "aero3d"))
    from panel_wings import rectangular_wing

    return rectangular_wing(6.0, "NACA 0012", n_span=n_span)


def split(n_chord: int, n_span: int, height, repeat: int) -> dict:
    """Time of each stage of one solve, and the kernel's and LU's flop rates."""
    import scipy.linalg

    from groundeffect.aero3d.panel_aircraft import reference_of
    from groundeffect.aero3d.panel_kernels import (BLEND, FAR_FIELD, FLOPS_FAR, FLOPS_NEAR,
                                                   panel_geometry, potential_influence)
    from groundeffect.aero3d.panel_solver import assemble_panel, solve_assembled_panel
    from groundeffect.aero3d.solver import _one_blas_thread
    from groundeffect.geometry.panel_mesh import build_panel_mesh

    g = wing(n_span)
    mesh, t_mesh = best(lambda: build_panel_mesh(g, n_chord=n_chord), repeat)
    ref = reference_of(g)
    system, t_asm = best(lambda: assemble_panel(mesh, ref, alpha=ALPHA, H=height), repeat)
    sol, t_sol = best(lambda: solve_assembled_panel(system)[0], repeat)
    p = system.panels
    ground = height is not None
    _, t_kernel = best(lambda: potential_influence(p.center, p, mirror_y=True, ground=ground,
                                                   self_index=np.arange(p.n_panels)), repeat)
    n = p.n_panels
    C = np.random.default_rng(0).standard_normal((n, n)) + n * np.eye(n)

    def lu():
        with _one_blas_thread():
            return scipy.linalg.lu_factor(C, check_finite=False)

    _, t_lu = best(lu, repeat)
    # near/far split of the pairs (all copies), from the distances
    copies = [(1, 1), (-1, 1)] + ([(1, -1), (-1, -1)] if ground else [])
    near = 0
    for sy, sz in copies:
        q = p.center * np.array([1.0, sy, sz])
        d2 = np.sum((q[:, None, :] - p.center[None, :, :]) ** 2, axis=-1)
        near += int(np.sum(d2 <= (BLEND * FAR_FIELD * p.diameter[None, :]) ** 2))
    total = n * n * len(copies)
    flops_kernel = near * FLOPS_NEAR + total * FLOPS_FAR
    flops_lu = 2.0 / 3.0 * n ** 3
    return {"panels": n, "n_chord": n_chord, "n_span": n_span, "ground": ground,
            "mesh_s": t_mesh, "assembly_s": t_asm, "kernel_s": t_kernel, "lu_s": t_lu,
            "post_s": t_sol, "near_fraction": near / total,
            "kernel_gflops": flops_kernel / t_kernel / 1e9, "lu_gflops": flops_lu / t_lu / 1e9,
            "CL": sol.CL, "CDi": sol.CDi}


def whole_process(n_chord: int, n_span: int) -> dict:
    """Wall time of a fresh Python process that imports, meshes and solves the half model at
    H = 0.5 c (the kernels load from numba's cache)."""
    code = (
        "import sys, numpy as np; sys.path.insert(0, 'tests/aero3d');"
        "from panel_wings import rectangular_wing;"
        "from groundeffect.aero3d.panel_aircraft import solve_panel_aircraft;"
        f"g = rectangular_wing(6.0, 'NACA 0012', n_span={n_span});"
        f"s = solve_panel_aircraft(g, alpha=np.radians(4.0), H=0.5, n_chord={n_chord});"
        "print(s.n_panels, s.CL)")
    import resource

    root = os.path.join(os.path.dirname(__file__), "..")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True,
                         check=True, env={**os.environ})
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    n, cl = out.stdout.split()
    return {"panels": int(n), "wall_s": wall, "cpu_s": cpu, "CL": float(cl),
            "load_average": os.getloadavg()}


def symmetry_and_images(n_chord: int, n_span: int, repeat: int) -> dict:
    """Assembly of the half model against the explicitly meshed full span (same panels both
    sides), and of the ground images against free air."""
    from groundeffect.aero3d.panel_aircraft import reference_of
    from groundeffect.aero3d.panel_solver import assemble_panel, solve_assembled_panel
    from groundeffect.geometry.panel_mesh import build_panel_mesh
    from groundeffect.geometry.surface_mesh import SurfaceMesh

    g = wing(n_span)
    half = build_panel_mesh(g, n_chord=n_chord)
    v = half.vertices
    nv = v.shape[0]
    # full span: mirror the half and merge the root vertices (y = 0)
    mirror = v * np.array([1.0, -1.0, 1.0])
    on_root = np.abs(v[:, 1]) < 1e-12
    remap = np.where(on_root, np.arange(nv), nv + np.arange(nv))
    full = SurfaceMesh(
        vertices=np.concatenate([v, mirror]),
        quads=np.concatenate([half.quads, remap[half.quads][:, ::-1]]),
        wake_upper=np.concatenate([half.wake_upper, half.wake_upper + half.n_panels]),
        wake_lower=np.concatenate([half.wake_lower, half.wake_lower + half.n_panels]),
        wake_nodes=np.concatenate([half.wake_nodes, remap[half.wake_nodes][:, ::-1]]),
        surface_index=np.concatenate([half.surface_index, half.surface_index]))
    ref = reference_of(g)
    out = {}
    for name, mesh in (("half", half), ("full", full)):
        for H in (None, 0.5):
            sys_, t = best(lambda: assemble_panel(mesh, ref, alpha=ALPHA, H=H), repeat)
            s = solve_assembled_panel(sys_)[0]
            out[f"{name}_{'ground' if H else 'free'}"] = {"panels": mesh.n_panels,
                                                           "assembly_s": t, "CL": s.CL}
    return out


def derivative_table(n_chord: int | None) -> dict:
    from groundeffect.config import load_aircraft
    from groundeffect.derivatives.aero_solver import panel_solver
    from groundeffect.derivatives.vlm_table import solve_vlm_derivatives

    ac = load_aircraft()
    t = time.perf_counter()
    c0 = time.process_time()
    r = solve_vlm_derivatives(ac, heights=[10, 5, 2, 1, 0.5],
                              solver=panel_solver(n_chord=n_chord))
    return {"wall_s": time.perf_counter() - t, "cpu_s": time.process_time() - c0,
            "panels": r.heights[0].trim.system.system.mesh.n_panels,
            "HS": [float(h.set.HS) for h in r.heights], "load_average": os.getloadavg()}


def scaling(sizes, repeat: int) -> list:
    from groundeffect.aero3d.panel_aircraft import reference_of
    from groundeffect.aero3d.panel_solver import assemble_panel
    from groundeffect.geometry.panel_mesh import build_panel_mesh

    rows = []
    for n_chord, n_span in sizes:
        g = wing(n_span)
        mesh = build_panel_mesh(g, n_chord=n_chord)
        ref = reference_of(g)
        tracemalloc.start()
        t = time.perf_counter()
        assemble_panel(mesh, ref, alpha=ALPHA, H=0.5)
        dt = time.perf_counter() - t
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        rows.append({"panels": mesh.n_panels, "assembly_s": dt, "peak_bytes": peak,
                     "bytes_per_N2": peak / mesh.n_panels ** 2})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    repeat = 1 if args.quick else 2
    from groundeffect.aero3d.panel_aircraft import solve_panel_aircraft

    solve_panel_aircraft(wing(4), alpha=ALPHA, H=0.5, n_chord=5)  # compile / load
    res = {"machine": machine()}
    big = (25, 80) if not args.quick else (12, 20)  # 2 * 25 * 80 + 25 = 4,025 panels
    res["whole_process_4000"] = whole_process(*big)
    res["split_4000"] = split(*big, 0.5, repeat)
    res["symmetry_images"] = symmetry_and_images(12, 20 if not args.quick else 8, repeat)
    res["derivative_table"] = derivative_table(None if not args.quick else 8)
    sizes = [(10, 25), (20, 25), (20, 50), (25, 80)] if not args.quick else [(8, 8), (8, 16)]
    rows = scaling(sizes, repeat)
    N = np.array([r["panels"] for r in rows], float)
    T = np.array([r["assembly_s"] for r in rows])
    k = float(np.polyfit(np.log(N[-2:]), np.log(T[-2:]), 1)[0]) if N.size > 1 else float("nan")
    per = max(r["bytes_per_N2"] for r in rows)
    res["scaling"] = {"rows": rows, "time_exponent_last_two": k,
                      "largest_panels_in_24GiB": int(np.sqrt(24 * GiB / per))}
    res["machine"]["load_average_end"] = os.getloadavg()
    if args.json:
        print(json.dumps(res, indent=1, default=float))
        return
    m = res["machine"]
    print(f"CPU {m['cpu']}, {m['cores']} cores, numba threads {m['numba_threads']}, BLAS "
          f"{m['blas_threads']}; load average {m['load_average']} (start), "
          f"{m['load_average_end']} (end)")
    w = res["whole_process_4000"]
    print(f"whole process, {w['panels']}-panel half model, H = 0.5 c: {w['wall_s']:.2f} s "
          f"wall, {w['cpu_s']:.2f} s CPU over all threads (load {w['load_average'][0]:.2f})")
    s = res["split_4000"]
    print(f"split at {s['panels']} panels: mesh {s['mesh_s']:.3f} s, assembly {s['assembly_s']:.3f}"
          f" s (kernel {s['kernel_s']:.3f} s, {s['kernel_gflops']:.2f} GFLOP/s, near pairs "
          f"{100 * s['near_fraction']:.1f} %), LU alone {s['lu_s']:.3f} s "
          f"({s['lu_gflops']:.2f} GFLOP/s), loads {s['post_s']:.3f} s")
    si = res["symmetry_images"]
    print("assembly: " + ", ".join(f"{k} {v['panels']} panels {v['assembly_s']:.3f} s "
                                   f"(CL {v['CL']:.5f})" for k, v in si.items()))
    print(f"  full / half: {si['full_ground']['assembly_s'] / si['half_ground']['assembly_s']:.2f}"
          f" (ground), ground / free: "
          f"{si['half_ground']['assembly_s'] / si['half_free']['assembly_s']:.2f} (half model)")
    d = res["derivative_table"]
    print(f"5-height derivative table, paper aircraft, {d['panels']} panels: {d['wall_s']:.1f} s "
          f"wall, {d['cpu_s']:.1f} s CPU (load {d['load_average'][0]:.2f}); HS "
          f"{np.round(d['HS'], 4).tolist()}")
    for r in rows:
        print(f"  N = {r['panels']:5d}: assembly {r['assembly_s']:.3f} s, peak "
              f"{r['peak_bytes'] / 2**20:.1f} MiB = {r['bytes_per_N2']:.1f} N^2 bytes")
    sc = res["scaling"]
    print(f"assembly time ~ N^{sc['time_exponent_last_two']:.2f} (last two sizes); memory "
          f"{per:.1f} N^2 bytes -> largest half model in 24 GiB: {sc['largest_panels_in_24GiB']}"
          " panels (LU time there ~ (N/4000)^3 x the 4,000-panel LU)")


if __name__ == "__main__":
    main()
