"""Capytaine reference for the zero- and infinite-frequency added mass of solveBem (`frequencyLimits: true`,
src/hydro/bem/limits.ts; tests/hydro/bemLimits.test.ts).

Capytaine solves omega = 0 (free surface dphi/dz = 0: Rankine source plus a positive image) and omega = inf (phi = 0:
negative image) directly. Cases, with the exact panels written to the JSON so both codes solve the same mesh:
a floating hemisphere (radius 1 m), a box barge (4 x 2 x 1 m), a truncated vertical cylinder (radius 1 m, draft 1 m)
in deep water at both limits, the cylinder at omega = inf in 2 m of water (Capytaine's finite-depth Green function at
infinite frequency), and a sphere of radius 1 m submerged at 3 m. No lid (no irregular frequencies at the limits).
Writes tests/fixtures/bem/limits.json: per case vertices, panels (0-based, normals into the fluid), rotation centre,
depth, and added_mass_zero / added_mass_infinite [kg, kg m, kg m^2] (6 x 6; null where not solved), rho.

Run:  OMP_NUM_THREADS=1 python3 tools/capytaine/limits.py
"""
import json
import os
import sys

import numpy as np
import capytaine as cpt

sys.path.insert(0, os.path.dirname(__file__))
from bem_references import box, cylinder  # noqa: E402  (the same panel generators as the other references)

RHO = 1025.0
OUT = os.path.join(os.path.dirname(__file__), '..', '..', 'tests', 'fixtures', 'bem', 'limits.json')


def sphere(radius, centre_z, n_theta, n_phi, lower_half=False):
    """Sphere (or its lower half) of quadrilateral panels on meridians and parallels, normals out of the body."""
    index, panels = {}, []

    def vid(p):
        # one id per distinct point (rounded to 1e-9 m), in order of first use
        return index.setdefault(tuple(np.round(p, 9)), len(index))

    top = np.pi / 2 if lower_half else np.pi
    for i in range(n_theta):
        for j in range(n_phi):
            t0, t1 = 2 * np.pi * i / n_theta, 2 * np.pi * (i + 1) / n_theta
            p0, p1 = top * j / n_phi, top * (j + 1) / n_phi

            def point(t, p):
                z = centre_z - radius * np.cos(p)
                if lower_half and abs(p - np.pi / 2) < 1e-12:
                    z = 0.0
                return [radius * np.sin(p) * np.cos(t), radius * np.sin(p) * np.sin(t), z]
            # phi from the bottom pole: (t0,p0) (t1,p0) (t1,p1) (t0,p1) runs counter-clockwise seen from outside
            q = [vid(point(t0, p0)), vid(point(t1, p0)), vid(point(t1, p1)), vid(point(t0, p1))]
            distinct = [v for k, v in enumerate(q) if v != q[k - 1]]
            if len(distinct) == 3:
                distinct.append(distinct[2])
            panels.append(distinct)
    return np.array(list(index), float), np.array(panels, int)


def limits(verts, panels, centre, depth, omegas):
    mesh = cpt.Mesh(verts, panels, name='limits')
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=centre), name='limits')
    solver = cpt.BEMSolver()
    out = {}
    for name, omega in omegas:
        problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=omega, rho=RHO, water_depth=depth) for d in body.dofs]
        results = solver.solve_all(problems, progress_bar=False)
        data = cpt.assemble_dataset(results, hydrostatics=False)
        a = data['added_mass'].sel(radiating_dof=list(body.dofs), influenced_dof=list(body.dofs)).values.squeeze()
        # capytaine's dataset is [influenced, radiating]: A_ij = force on i by motion j, as solveBem's A[i][j]
        out[name] = a.tolist()
        out[name.replace('added_mass', 'damping')] = float(np.abs(data['radiation_damping'].values).max())
    return out


def main():
    both = [('added_mass_zero', 0.0), ('added_mass_infinite', np.inf)]
    cases = {
        'hemisphere': (sphere(1.0, 0.0, 24, 8, lower_half=True), [0, 0, 0], np.inf, both),
        'box': (box(4.0, 2.0, 1.0, 8, 4, 2), [0, 0, 0], np.inf, both),
        'cylinder': (cylinder(1.0, 1.0, 24, 4, 3), [0, 0, 0], np.inf, both),
        'cylinder_depth': (cylinder(1.0, 1.0, 24, 4, 3), [0, 0, 0], 2.0, [('added_mass_infinite', np.inf)]),
        'sphere_submerged': (sphere(1.0, -3.0, 24, 12), [0, 0, -3.0], np.inf, both),
    }
    result = {'source': 'tools/capytaine/limits.py', 'capytaine': cpt.__version__, 'rho': RHO, 'cases': {}}
    for name, ((verts, panels), centre, depth, omegas) in cases.items():
        entry = {'vertices': verts.tolist(), 'panels': panels.tolist(), 'rotation_center': centre, 'depth': None if np.isinf(depth) else depth,
                 'added_mass_zero': None, 'added_mass_infinite': None}
        entry.update(limits(verts, panels, centre, depth, omegas))
        result['cases'][name] = entry
        print(name, len(panels), 'panels', {k: (np.array(v)[2, 2] if isinstance(v, list) else v) for k, v in entry.items() if k.startswith(('added', 'damp'))})
    with open(OUT, 'w') as f:
        json.dump(result, f, separators=(',', ':'))


if __name__ == '__main__':
    main()
