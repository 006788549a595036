"""Capytaine reference results for the panel-method solver tests (tests/hydro/bem*.test.ts).

Builds the test meshes here (exact panels written to the JSON, so both codes use the same panels and the same
interior lid), solves them with Capytaine (one thread: OMP_NUM_THREADS=1) and writes tests/fixtures/bem/<case>.json:
  mesh: { vertices [[x,y,z]...], panels [[i,j,k,l]...] (0-based, normals into the fluid) } per body, lid likewise,
  rotation centres, mass, centre of gravity, rho, g, periods [s], headings [rad],
  added_mass[iP][i][j], damping[iP][i][j], excitation_re/im[iP][iH][i] (e^{+iωt}: conjugate of Capytaine's),
  noLid: the same without the lids, capytaine version. (Restoring is checked against closed forms instead:
  Capytaine's hydrostatic stiffness of bodies away from the origin uses another reference.)

Capytaine settings (ACCURATE below, recorded in each JSON as `capytaineSettings`): every hull and lid mesh with
`with_quadrature("Gauss-Legendre 2")` (2 × 2 points per panel for the wave part of the Green function instead of the
default one point at the centroid) and `Delhommeau(gf_singularities="low_freq_with_rankine_part")` (the 2k/r₁ term of
the vertical derivative of the wave part integrated exactly with the reflected Rankine term, as solveBem does, instead
of at the quadrature points). With the defaults, the lid panels' self-influence takes 2k A/r₁ at r₁ = 2 × the lid's
depth (1 % of a panel size), which overweights the lid rows and moves the results by up to 4 % of the diagonal scale
(docs/BEM.md, "Irregular frequencies: the lid"); `--default-settings` regenerates with Capytaine's defaults.
At finite depth the Rankine-part option is not used (gf_singularities="low_freq", Gauss-Legendre 2 only): in Capytaine
3.0 it changes the heave coefficients of the Wigley hull in 4 m of water by 11 % (B33) and 21 % (A33) even without a
lid, against 0.1–0.2 % in deep water, so it is not consistent there.

Run:  OMP_NUM_THREADS=1 python3 tools/capytaine/bem_references.py [case ...] [--default-settings]
"""
import json
import os
import sys
import time

import numpy as np
import capytaine as cpt

RHO = 1025.0
G = 9.81
ACCURATE = '--default-settings' not in sys.argv
QUADRATURE = 'Gauss-Legendre 2' if ACCURATE else None
GF_SINGULARITIES = 'low_freq_with_rankine_part' if ACCURATE else 'low_freq'


def gf_singularities(depth):
    """Capytaine's gf_singularities for a depth (see above: the Rankine-part variant in deep water only)."""
    return GF_SINGULARITIES if np.isinf(depth) else 'low_freq'


def settings(depth):
    return {'capytaine': cpt.__version__, 'green_function': 'Delhommeau', 'quadrature_method': QUADRATURE or 'default (one point at the centroid)', 'gf_singularities': gf_singularities(depth)}
OUT = os.path.join(os.path.dirname(__file__), '..', '..', 'tests', 'fixtures', 'bem')


def cylinder(radius, draft, n_theta, n_z, n_r):
    """Truncated vertical cylinder, wetted surface only, normals out of the body."""
    verts, panels = [], []

    def vid(p):
        verts.append(p)
        return len(verts) - 1

    th = np.linspace(0, 2 * np.pi, n_theta + 1)[:-1]
    zs = np.linspace(0, -draft, n_z + 1)
    side = [[vid([radius * np.cos(t), radius * np.sin(t), z]) for t in th] for z in zs]
    for a in range(n_z):
        for b in range(n_theta):
            b2 = (b + 1) % n_theta
            # counter-clockwise seen from outside: (top b, bottom b, bottom b2, top b2)
            panels.append([side[a][b], side[a + 1][b], side[a + 1][b2], side[a][b2]])
    rs = np.linspace(radius, 0, n_r + 1)
    rings = [side[n_z]] + [[vid([r * np.cos(t), r * np.sin(t), -draft]) for t in th] for r in rs[1:-1]]
    centre = vid([0.0, 0.0, -draft])
    for a in range(len(rings)):
        for b in range(n_theta):
            b2 = (b + 1) % n_theta
            if a + 1 < len(rings):
                # seen from below (normal −z): outer b, inner b... choose order so the normal points down
                panels.append([rings[a][b], rings[a + 1][b], rings[a + 1][b2], rings[a][b2]])
            else:
                panels.append([rings[a][b], centre, rings[a][b2], rings[a][b2]])
    return np.array(verts, float), np.array(panels, int)


def wigley(length, beam, draft, n_x, n_z):
    """Wigley hull y = ±(B/2)(1 − (2x/L)²)(1 − (z/T)²), wetted surface, cosine spacing in x."""
    verts, panels = [], []
    xs = -0.5 * length * np.cos(np.linspace(0, np.pi, n_x + 1))
    zs = np.linspace(0, -draft, n_z + 1)
    idx = {}
    for side in (1, -1):
        for a, z in enumerate(zs):
            for b, x in enumerate(xs):
                y = side * 0.5 * beam * (1 - (2 * x / length) ** 2) * (1 - (z / draft) ** 2)
                key = (side if abs(y) > 1e-12 else 0, a, b)
                if key not in idx:
                    idx[key] = len(verts)
                    verts.append([x, y, z])
                idx[(side, a, b)] = idx[key]
        for a in range(n_z):
            for b in range(n_x):
                q = [idx[(side, a, b)], idx[(side, a + 1, b)], idx[(side, a + 1, b + 1)], idx[(side, a, b + 1)]]
                if side == 1:
                    q = q[::-1]
                # drop repeated vertices (bow, stern, keel): triangles repeat the last index
                u = []
                for v in q:
                    if v not in u:
                        u.append(v)
                if len(u) < 3:
                    continue
                while len(u) < 4:
                    u.append(u[-1])
                panels.append(u)
    return np.array(verts, float), np.array(panels, int)


def box(length, beam, draft, nx, ny, nz, centre=(0.0, 0.0)):
    """Rectangular barge, wetted surface (4 sides + bottom), normals out of the body."""
    cx, cy = centre
    verts, panels = [], []
    cache = {}

    def vid(p):
        key = tuple(np.round(p, 9))
        if key not in cache:
            cache[key] = len(verts)
            verts.append(list(p))
        return cache[key]

    def face(origin, du, dv, nu, nv):
        o, du, dv = np.array(origin, float), np.array(du, float), np.array(dv, float)
        for a in range(nu):
            for b in range(nv):
                p0 = o + du * a / nu + dv * b / nv
                p1 = o + du * (a + 1) / nu + dv * b / nv
                p2 = o + du * (a + 1) / nu + dv * (b + 1) / nv
                p3 = o + du * a / nu + dv * (b + 1) / nv
                panels.append([vid(p0), vid(p1), vid(p2), vid(p3)])

    L, B, T = length, beam, draft
    x0, y0 = cx - L / 2, cy - B / 2
    # each face: du × dv points out of the body
    face([x0, y0, -T], [0, B, 0], [L, 0, 0], ny, nx)  # bottom, normal −z
    face([x0, y0, 0], [0, 0, -T], [L, 0, 0], nz, nx)  # y = y0 side, normal −y
    face([x0, y0 + B, 0], [L, 0, 0], [0, 0, -T], nx, nz)  # y = y0+B, normal +y
    face([x0, y0, 0], [0, B, 0], [0, 0, -T], ny, nz)  # x = x0, normal −x
    face([x0 + L, y0, 0], [0, 0, -T], [0, B, 0], nz, ny)  # x = x0+L, normal +x
    return np.array(verts, float), np.array(panels, int)


def star_lid(verts, panels):
    """Interior lid like src/hydro/bem/solver.ts waterplaneLid (star-shaped waterplane): each waterline edge joined to
    the waterplane centroid by a sector cut into rings (mean waterline distance / mean hull panel size), at z = −1 % of the ring
    width (normals are set downwards by both solvers)."""
    segs = []
    areas = []
    for q in panels:
        p = [verts[i] for i in q]
        areas.append(0.5 * np.linalg.norm(np.cross(p[2] - p[0], p[3] - p[1])))
        for e in range(4):
            a, b = q[e], q[(e + 1) % 4]
            if a != b and abs(verts[a][2]) < 1e-9 and abs(verts[b][2]) < 1e-9:
                segs.append((verts[a][:2], verts[b][:2]))
    size = np.sqrt(sum(areas) / len(panels))
    area2 = cxs = cys = 0.0
    for (ax, ay), (bx, by) in segs:
        cr = ax * by - ay * bx
        area2 += cr
        cxs += (ax + bx) * cr
        cys += (ay + by) * cr
    cx, cy = cxs / (3 * area2), cys / (3 * area2)
    reach = max(max(np.hypot(a[0] - cx, a[1] - cy), np.hypot(b[0] - cx, b[1] - cy)) for a, b in segs)
    mean_reach = np.mean([(np.hypot(a[0] - cx, a[1] - cy) + np.hypot(b[0] - cx, b[1] - cy)) / 2 for a, b in segs])
    rings = max(1, int(np.floor(mean_reach / size + 0.5)))
    z = -0.01 * reach / rings
    lv, lp = [], []
    for (ax, ay), (bx, by) in segs:
        for r in range(rings):
            t0, t1 = r / rings, (r + 1) / rings
            n0 = len(lv)
            lv += [[cx + t0 * (ax - cx), cy + t0 * (ay - cy), z], [cx + t1 * (ax - cx), cy + t1 * (ay - cy), z],
                   [cx + t1 * (bx - cx), cy + t1 * (by - cy), z], [cx + t0 * (bx - cx), cy + t0 * (by - cy), z]]
            lp.append([n0, n0 + 1, n0 + 2, n0 + 2] if r == 0 else [n0, n0 + 1, n0 + 2, n0 + 3])
    return np.array(lv, float), np.array(lp, int)


def capytaine_body(name, verts, panels, lid, centre, mass, cog):
    mesh = cpt.Mesh(verts, panels, name=name)
    lid_mesh = cpt.Mesh(lid[0], lid[1], name=name + '_lid') if lid is not None else None
    if QUADRATURE is not None:
        mesh = mesh.with_quadrature(QUADRATURE)
        lid_mesh = lid_mesh.with_quadrature(QUADRATURE) if lid_mesh is not None else None
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh, dofs=cpt.rigid_body_dofs(rotation_center=centre), center_of_mass=cog, mass=mass, name=name)
    return body


def solve(cbodies, periods, headings, depth=np.inf):
    body = cbodies[0] if len(cbodies) == 1 else cpt.FloatingBody.join_bodies(*cbodies)
    dofs = list(body.dofs)
    omegas = 2 * np.pi / np.array(periods)
    solver = cpt.BEMSolver(green_function=cpt.Delhommeau(gf_singularities=gf_singularities(depth)))
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=RHO, g=G, water_depth=depth) for w in omegas for d in dofs]
    problems += [cpt.DiffractionProblem(body=body, wave_direction=h, omega=w, rho=RHO, g=G, water_depth=depth) for w in omegas for h in headings]
    t0 = time.time()
    results = solver.solve_all(problems, progress_bar=False)
    elapsed = time.time() - t0
    ds = cpt.assemble_dataset(results)
    n = len(dofs)
    A = np.zeros((len(periods), n, n))
    B = np.zeros((len(periods), n, n))
    X = np.zeros((len(periods), len(headings), n), complex)
    for ip, w in enumerate(omegas):
        A[ip] = ds['added_mass'].sel(omega=w).transpose('influenced_dof', 'radiating_dof').values
        B[ip] = ds['radiation_damping'].sel(omega=w).transpose('influenced_dof', 'radiating_dof').values
        for ih, h in enumerate(headings):
            f = (ds['Froude_Krylov_force'] + ds['diffraction_force']).sel(omega=w, wave_direction=h).values
            X[ip, ih] = np.conj(f)  # e^{-iwt} -> e^{+iwt}
    return dofs, A, B, X, elapsed


def run_case(name, bodies, periods, headings, note, depth=np.inf):
    """bodies: list of dict(name, verts, panels, lid, centre, mass, cog). Solved with the lids and without."""
    cbodies = [capytaine_body(b['name'], b['verts'], b['panels'], b['lid'], b['centre'], b['mass'], b['cog']) for b in bodies]
    dofs, A, B, X, elapsed = solve(cbodies, periods, headings, depth)
    plain = [capytaine_body(b['name'], b['verts'], b['panels'], None, b['centre'], b['mass'], b['cog']) for b in bodies]
    _, A0, B0, X0, _ = solve(plain, periods, headings, depth)
    out = {
        'source': 'Capytaine %s (https://github.com/capytaine/capytaine, GPL-3.0), generated by tools/capytaine/bem_references.py' % cpt.__version__,
        'note': note,
        'capytaineSettings': settings(depth),
        'rho': RHO, 'g': G, 'depth': 'infinity' if np.isinf(depth) else float(depth),
        'periods': list(map(float, periods)), 'headings': list(map(float, headings)),
        'bodies': [{
            'name': b['name'],
            'vertices': b['verts'].tolist(), 'panels': b['panels'].tolist(),
            'lidVertices': b['lid'][0].tolist() if b['lid'] is not None else [],
            'lidPanels': b['lid'][1].tolist() if b['lid'] is not None else [],
            'rotationCenter': list(map(float, b['centre'])), 'mass': float(b['mass']), 'centerOfGravity': list(map(float, b['cog'])),
        } for b in bodies],
        'dofs': dofs,
        'addedMass': A.tolist(), 'damping': B.tolist(),
        'excitationRe': X.real.tolist(), 'excitationIm': X.imag.tolist(),
        'noLid': {'addedMass': A0.tolist(), 'damping': B0.tolist(), 'excitationRe': X0.real.tolist(), 'excitationIm': X0.imag.tolist()},
        'capytaineSeconds': elapsed,
    }
    with open(os.path.join(OUT, name + '.json'), 'w') as f:
        json.dump(out, f)
    print(name, 'panels', sum(len(b['panels']) for b in bodies), 'lid', sum(len(b['lid'][1]) if b['lid'] is not None else 0 for b in bodies), 'time %.2f s' % elapsed)


def displaced(verts, panels):
    v = 0.0
    for q in panels:
        p = [verts[i] for i in q]
        for tri in ((p[0], p[1], p[2]), (p[0], p[2], p[3])):
            a, b, c = tri
            s = 0.5 * np.cross(b - a, c - a)
            v += (a[2] + b[2] + c[2]) / 3 * s[2]
    return v


def main():
    os.makedirs(OUT, exist_ok=True)
    which = [a for a in sys.argv[1:] if not a.startswith('--')] or ['cylinder', 'wigley', 'wigley_depth', 'boxes', 'cylinder_refine']
    if 'cylinder' in which:
        v, p = cylinder(2.0, 2.0, 16, 4, 3)
        lid = star_lid(v, p)
        m = RHO * displaced(v, p)
        run_case('cylinder', [dict(name='cylinder', verts=v, panels=p, lid=lid, centre=(0, 0, 0), mass=m, cog=(0, 0, -0.5))],
                 [2.5, 3.0, 4.0, 6.0, 10.0], [0.0, np.pi / 4], 'truncated vertical cylinder R = 2 m, draft 2 m, with lid')
    if 'wigley' in which:
        v, p = wigley(20.0, 2.0, 1.25, 16, 4)
        lid = star_lid(v, p)
        m = RHO * displaced(v, p)
        run_case('wigley', [dict(name='wigley', verts=v, panels=p, lid=lid, centre=(0, 0, 0), mass=m, cog=(0, 0, -0.3))],
                 [2.5, 3.5, 5.0, 8.0], [np.pi, 3 * np.pi / 4, np.pi / 2], 'Wigley hull L = 20 m, B = 2 m, T = 1.25 m, with lid')
    if 'wigley_depth' in which:
        v, p = wigley(20.0, 2.0, 1.25, 16, 4)
        lid = star_lid(v, p)
        m = RHO * displaced(v, p)
        run_case('wigley_depth', [dict(name='wigley', verts=v, panels=p, lid=lid, centre=(0, 0, 0), mass=m, cog=(0, 0, -0.3))],
                 [2.5, 3.5, 5.0, 8.0, 12.0], [np.pi, 3 * np.pi / 4, np.pi / 2], 'Wigley hull L = 20 m, B = 2 m, T = 1.25 m in water 4 m deep, with lid', depth=4.0)
    if 'boxes' in which:
        bodies = []
        for i, yc in enumerate((-4.0, 4.0)):
            v, p = box(12.0, 4.0, 2.0, 12, 4, 2, (0.0, yc))
            lid = star_lid(v, p)
            m = RHO * displaced(v, p)
            bodies.append(dict(name='box%d' % (i + 1), verts=v, panels=p, lid=lid, centre=(0.0, yc, 0.0), mass=m, cog=(0.0, yc, -0.5)))
        run_case('boxes', bodies, [4.5, 6.0, 9.0, 12.0], [np.pi / 2, 3 * np.pi / 4, np.pi], 'two boxes 12 × 4 × 2 m side by side, centres y = ±4 m (4 m gap), with lids')
    if 'cylinder_refine' in which:
        for level, (nt, nz, nr) in enumerate([(12, 3, 2), (24, 6, 4), (48, 12, 8)]):
            v, p = cylinder(2.0, 2.0, nt, nz, nr)
            run_case('cylinder_refine%d' % level, [dict(name='cylinder', verts=v, panels=p, lid=None, centre=(0, 0, 0), mass=RHO * displaced(v, p), cog=(0, 0, -0.5))],
                     [4.0], [0.0], 'cylinder refinement level %d (no lid)' % level)


if __name__ == '__main__':
    main()
