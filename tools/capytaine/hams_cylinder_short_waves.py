"""Capytaine reference for short waves on coarse panels with an interior lid (tests/hydro/bemShortWaves.test.ts).

HAMS's certification cylinder (radius 1 m, draft 0.5 m, 276 hull panels of about 0.2 m and its own 132-panel
waterplane lid, tests/fixtures/external/hams-cylinder/{HullMesh,WaterplaneMesh}.pnl, Apache-2.0, from
https://github.com/YingyiLiu/HAMS @ 578d74aa144ce1f4f05453d672d52f5f6f69bc6a, CertTest/Cylinder/Input/) in deep
water at T = 0.58, 0.709 s (kR = 12 and 8: 1.9 and 2.7 panels per wavelength) and 1, 2 s, with and without the lid,
Capytaine 3.0 with the accurate settings of bem_references.py (Gauss-Legendre 2 on hull and lid panels, the 2k/r1
term integrated exactly). Writes tests/fixtures/bem/hams_cylinder_short.json in the format of the other cases.

Run:  OMP_NUM_THREADS=1 python3 tools/capytaine/hams_cylinder_short_waves.py   (about half a minute)
"""
import os

import numpy as np

from bem_references import RHO, run_case

HERE = os.path.dirname(__file__)
MESHES = os.path.join(HERE, '..', '..', 'tests', 'fixtures', 'external', 'hams-cylinder')


def read_pnl(name):
    """A HAMS .pnl mesh: nodes `id x y z`, panels `id n v1 .. vn` (1-based); triangles repeat their last vertex."""
    with open(os.path.join(MESHES, name)) as f:
        lines = f.read().split('\n')
    header = next(i for i, l in enumerate(lines) if 'Number of Panels' in l)
    n_panels, n_nodes = (int(t) for t in lines[header + 1].split()[:2])
    start = next(i for i, l in enumerate(lines) if '#Start Definition of Node Coordinates' in l)
    verts = np.array([[float(t) for t in lines[start + k].split()[1:4]] for k in range(1, n_nodes + 1)])
    start = next(i for i, l in enumerate(lines) if '#Start Definition of Node Relations' in l)
    panels = []
    for k in range(1, n_panels + 1):
        t = [int(x) for x in lines[start + k].split()]
        ids = [v - 1 for v in t[2:2 + t[1]]]
        panels.append(ids + [ids[-1]] * (4 - len(ids)))
    return verts, np.array(panels)


def main():
    verts, panels = read_pnl('HullMesh.pnl')
    lid = read_pnl('WaterplaneMesh.pnl')
    mass = RHO * np.pi * 1.0 ** 2 * 0.5
    body = dict(name='cylinder', verts=verts, panels=panels, lid=lid, centre=(0.0, 0.0, 0.0), mass=mass, cog=(0.0, 0.0, -0.25))
    run_case('hams_cylinder_short', [body], [0.58, 0.709, 1.0, 2.0], [0.0],
             'HAMS certification cylinder (r = 1 m, T = 0.5 m, 276 + 132 lid panels) at short waves, deep water')


if __name__ == '__main__':
    main()
