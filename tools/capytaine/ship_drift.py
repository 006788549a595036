"""Far-field (momentum) mean drift of the FPSO and the Suezmax of data/fpso and data/suezmax, each alone, with
Capytaine 3.0, written as WAMIT .8 files (the method of tools/capytaine/barge_drift.py applied to the two ships).

Each hull is the box of its case JSON (length x beam x draft, deep water, mass matrix from that file, rotation
centre at the waterline origin), meshed with about 600 panels and a waterplane lid; same periods and headings as the
case. Radiation and diffraction with Kochin functions, free-floating RAOs, then
capytaine.post_pro.far_field_mean_drift_force (Maruo / Newman far field: surge, sway, yaw), per unit wave amplitude
squared, nondimensionalised as WAMIT does (F / (rho g A^2 L), M / (rho g A^2 L^2), L = ULEN = 1 m), unidirectional
rows BETA1 = BETA2. The operations page uses them as each ship's own drift alongside the other (no shielding).

Run: OMP_NUM_THREADS=1 python3 tools/capytaine/ship_drift.py [fpso|suezmax]   (writes data/<case>/<case>.8)
"""
import json
import os
import sys
import time

import numpy as np
import xarray as xr
import capytaine as cpt
from capytaine.post_pro import rao
from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

from boxes import wetted_box

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RESOLUTION = {'fpso': (40, 8, 3), 'suezmax': (36, 8, 4)}


def run(name):
    case = json.load(open(os.path.join(ROOT, 'data', name, f'{name}.json')))
    spec = case['bodies'][0]
    rho, g = case['rho'], case['g']
    L, B, T = spec['length'], spec['beam'], spec['draft']
    start = time.time()
    mesh = wetted_box((L, B, T), (0, 0, -T / 2), RESOLUTION[name], name)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=-0.01 * T), dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)), center_of_mass=(0, 0, spec['zG']), mass=spec['mass'], name=name)
    body.inertia_matrix = body.add_dofs_labels_to_matrix(np.array(spec['mass_matrix']))
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
    periods = np.array(case['periods'])
    headings_deg = np.array(case['headings_deg'])
    # 360° is 0° again: solve the distinct directions only.
    unique_deg = np.unique(np.mod(headings_deg, 360.0))
    test_matrix = xr.Dataset(coords={
        'omega': 2 * np.pi / periods,
        'wave_direction': np.radians(unique_deg),
        'radiating_dof': list(body.dofs),
        'water_depth': [np.inf],
        'rho': [rho],
        'g': [g],
        'theta': np.linspace(-0.2, 2 * np.pi + 0.2, 400),
    })
    dataset = cpt.BEMSolver().fill_dataset(test_matrix, body, n_jobs=1)
    drift = far_field_mean_drift_force(rao(dataset), dataset)
    rows = []
    for period in periods:
        for beta_deg in headings_deg:
            k = int(np.argmin(np.abs(unique_deg - np.mod(beta_deg, 360.0))))
            for dof, key in ((1, 'surge'), (2, 'sway'), (6, 'yaw')):
                v = drift[f'drift_force_{key}'].sel(omega=2 * np.pi / period, method='nearest').isel(wave_direction_k=k, wave_direction_l=k).values
                nd = float(np.real(v)) / (rho * g)
                rows.append(f'{period:14.6E}{beta_deg:11.3f}{beta_deg:11.3f}{dof:6d}{abs(nd):15.6E}{(0.0 if nd >= 0 else 180.0):11.3f}{nd:15.6E}{0.0:15.6E}')
    with open(os.path.join(ROOT, 'data', name, f'{name}.8'), 'w') as f:
        f.write('\n'.join(rows) + '\n')
    print(name, 'done', round(time.time() - start, 1), 's', mesh.nb_faces, 'panels')


for n in (sys.argv[1:] or ['fpso', 'suezmax']):
    run(n)
