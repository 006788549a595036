#!/usr/bin/env python3
"""Capytaine reference for the panel-method validation on a spec hull (tests/hydro/bemSpecHull.test.ts).

Reads a case file written by the test (tests/fixtures/bem/<case>/case.json: the .gdf of meshFromHull's panels, the
mass properties, periods and headings), solves the same radiation and diffraction problems with Capytaine on the
same panels, and writes tests/fixtures/bem/<case>/capytaine.json. Run from the repository root:

    OMP_NUM_THREADS=1 python3 tools/capytaine/spec_hull_reference.py tests/fixtures/bem/psv/case.json

Conventions of the output (those of vessel-hydro, CONVENTIONS.md): SI units, DOFs surge, sway, heave, roll,
pitch, yaw about the case's rotation centre; e^{+iωt} time dependence, so Capytaine's complex values (e^{-iωt})
are conjugated; phases relative to the incident wave at the earth origin; headings are propagation directions
(0 = towards +x), as Capytaine's wave_direction. Exciting force = Froude–Krylov + diffraction, per metre of wave
amplitude. Capytaine's hydrostatic_stiffness includes the weight terms with the displaced mass (ρ∇) at the centre
of gravity, so the case's mass should be ρ∇ of the mesh (a freely floating body); the scalar hydrostatics
(volume, centre of buoyancy, waterplane area, metacentric radii …) are written too. Capytaine is GPL-3.0; its outputs (this JSON) are data computed by it, kept with this generator.

Capytaine settings (as tools/capytaine/bem_references.py, recorded in the output as `capytaine_settings`): hull and lid
meshes with `with_quadrature("Gauss-Legendre 2")` and, in deep water, `Delhommeau(gf_singularities=
"low_freq_with_rankine_part")`; Capytaine's one-point default moves the roll damping of this hull by 4 % of its scale
(docs/BEM.md). `--default-settings` uses Capytaine's defaults instead.
"""
import json
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
ACCURATE = "--default-settings" not in sys.argv
QUADRATURE = "Gauss-Legendre 2" if ACCURATE else None
GF_SINGULARITIES = "low_freq_with_rankine_part" if ACCURATE else "low_freq"

import numpy as np  # noqa: E402
import capytaine as cpt  # noqa: E402


def main(case_path: str) -> None:
    folder = os.path.dirname(os.path.abspath(case_path))
    with open(case_path, encoding="utf-8") as f:
        case = json.load(f)
    rho = case["rho"]
    g = case["g"]
    depth = case.get("depth")  # null = infinite
    mesh = cpt.load_mesh(os.path.join(folder, case["mesh"]), file_format="gdf")
    rc = tuple(case["rotation_center"])
    cog = tuple(case["center_of_gravity"])
    lid = mesh.generate_lid(z=case.get("lid_z", -0.01)) if case.get("lid", True) else None
    lid_panels = {"vertices": np.asarray(lid.vertices).tolist(), "panels": np.asarray(lid.faces).tolist()} if lid is not None else None
    if QUADRATURE is not None:
        mesh = mesh.with_quadrature(QUADRATURE)
        lid = lid.with_quadrature(QUADRATURE) if lid is not None else None
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=rc), center_of_mass=cog, mass=case["mass"], name=case["name"])
    # Mass matrix about the rotation centre from the radii of gyration about the centre of gravity.
    m = case["mass"]
    k = case["radii_of_gyration"]
    r = np.array(cog) - np.array(rc)
    S = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    inertia_g = np.diag([m * k[0] ** 2, m * k[1] ** 2, m * k[2] ** 2])
    M = np.zeros((6, 6))
    M[:3, :3] = m * np.eye(3)
    M[:3, 3:] = -m * S
    M[3:, :3] = m * S
    M[3:, 3:] = inertia_g - m * S @ S
    body.inertia_matrix = body.add_dofs_labels_to_matrix(M)
    own_stiffness = np.array(body.compute_hydrostatic_stiffness(rho=rho, g=g).values, dtype=float)
    # The case may give the restoring to use for the RAOs (e.g. from the ship's offsets, exact where Capytaine's
    # one-point-per-panel waterplane moments are not); else Capytaine's own.
    K = np.array(case["hydrostatic_stiffness"], dtype=float) if "hydrostatic_stiffness" in case else own_stiffness
    body.hydrostatic_stiffness = body.add_dofs_labels_to_matrix(K)
    hydrostatics = body.compute_hydrostatics(rho=rho, g=g)

    periods = np.array(case["periods"], dtype=float)
    omegas = 2 * np.pi / periods
    headings = np.radians(np.array(case["headings_deg"], dtype=float))
    water_depth = np.inf if depth is None else float(depth)
    problems = []
    for w in omegas:
        for dof in body.dofs:
            problems.append(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=w, rho=rho, g=g, water_depth=water_depth))
        for b in headings:
            problems.append(cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=rho, g=g, water_depth=water_depth))
    gf_singularities = GF_SINGULARITIES if depth is None else "low_freq"  # see bem_references.py for finite depth
    solver = cpt.BEMSolver(green_function=cpt.Delhommeau(gf_singularities=gf_singularities))
    started = time.perf_counter()
    results = solver.solve_all(problems, n_jobs=1, progress_bar=False)
    elapsed = time.perf_counter() - started
    ds = cpt.assemble_dataset(results, hydrostatics=True)
    ds = ds.sortby("omega", ascending=False)  # ascending periods
    # RAOs from Capytaine's coefficients with the case's mass matrix M and restoring K, solved here:
    # [-ω²(M + A) - iωB + K] ξ = F (Capytaine's e^{-iωt}). Not cpt.post_pro.rao(ds): in Capytaine 3.0 the dataset of
    # assemble_dataset(hydrostatics=True) carries compute_rigid_body_inertia() and compute_hydrostatic_stiffness() of
    # the mesh instead of the matrices set on the body above (roll inertia 2.22e8 instead of 2.61e8 kg m² and C44
    # 1.26e8 instead of 1.43e8 N m for this PSV), which made its roll RAO a different system.

    dofs = list(body.dofs)
    nP, nH = len(periods), len(headings)

    def omega_index(w):
        return int(np.argmin(np.abs(ds.omega.values - w)))

    def heading_index(b):
        return int(np.argmin(np.abs(ds.wave_direction.values - b)))

    added = np.zeros((nP, 6, 6))
    damping = np.zeros((nP, 6, 6))
    ex = np.zeros((nP, nH, 6), dtype=complex)
    xi = np.zeros((nP, nH, 6), dtype=complex)
    for ip, w in enumerate(omegas):
        io = omega_index(w)
        for i, di in enumerate(dofs):
            for j, dj in enumerate(dofs):
                added[ip, i, j] = float(ds.added_mass.isel(omega=io).sel(radiating_dof=dj, influenced_dof=di))
                damping[ip, i, j] = float(ds.radiation_damping.isel(omega=io).sel(radiating_dof=dj, influenced_dof=di))
        for ih, b in enumerate(headings):
            ib = heading_index(b)
            for i, di in enumerate(dofs):
                ex[ip, ih, i] = complex(ds.excitation_force.isel(omega=io, wave_direction=ib).sel(influenced_dof=di))
            impedance = -w**2 * (M + added[ip]) - 1j * w * damping[ip] + K
            xi[ip, ih] = np.linalg.solve(impedance, ex[ip, ih])
    # e^{-iωt} (Capytaine) -> e^{+iωt} (vessel-hydro, WAMIT): complex conjugate.
    ex = np.conj(ex)
    xi = np.conj(xi)
    out = {
        "source": "Capytaine %s (Delhommeau Green function, indirect method, %s quadrature, gf_singularities=%s), generated by tools/capytaine/spec_hull_reference.py from %s" % (cpt.__version__, QUADRATURE or "one-point", gf_singularities, os.path.basename(case_path)),
        "capytaine_settings": {"capytaine": cpt.__version__, "green_function": "Delhommeau", "quadrature_method": QUADRATURE or "default (one point at the centroid)", "gf_singularities": gf_singularities},
        "license": "Data computed with Capytaine (GPL-3.0); the numbers are results, kept with their generator.",
        "conventions": "SI; DOFs surge, sway, heave, roll, pitch, yaw about rotation_center; e^{+i omega t} (Capytaine values conjugated); phase reference: incident wave at the earth origin; headings = propagation direction [rad]; excitation = Froude-Krylov + diffraction per metre of wave amplitude; RAOs per metre of wave amplitude [m/m, rad/m] with no external damping, with hydrostatic_stiffness (see its source).",
        "capytaine_version": cpt.__version__,
        "panel_count": int(mesh.nb_faces),
        "lid_panel_count": int(lid.nb_faces) if lid is not None else 0,
        "lid": lid_panels,
        "elapsed_s_one_thread": elapsed,
        "rho": rho,
        "g": g,
        "depth": depth,
        "rotation_center": list(rc),
        "center_of_gravity": list(cog),
        "mass": m,
        "mass_matrix": M.tolist(),
        "periods": periods.tolist(),
        "headings": headings.tolist(),
        "added_mass": added.tolist(),
        "radiation_damping": damping.tolist(),
        "excitation_re": ex.real.tolist(),
        "excitation_im": ex.imag.tolist(),
        "rao_re": xi.real.tolist(),
        "rao_im": xi.imag.tolist(),
        "hydrostatic_stiffness": K.tolist(),
        "hydrostatic_stiffness_source": case.get("hydrostatic_stiffness_source", "Capytaine compute_hydrostatic_stiffness"),
        "capytaine_hydrostatic_stiffness": own_stiffness.tolist(),
        "hydrostatics": {key: (np.asarray(value).tolist() if np.ndim(value) else float(value)) for key, value in hydrostatics.items() if key not in ("hydrostatic_stiffness", "inertia_matrix")},
    }
    target = os.path.join(folder, "capytaine.json")
    with open(target, "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote %s (%d panels, %d periods x %d headings, %.1f s)" % (target, mesh.nb_faces, nP, nH, elapsed))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 1:
        sys.exit("usage: spec_hull_reference.py tests/fixtures/bem/<case>/case.json [--default-settings]")
    main(args[0])
