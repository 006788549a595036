"""Far-field (momentum) mean drift of the box barge of data/barge with Capytaine 3.0, written as a WAMIT .8 file.

Same body as data/barge/barge.json (100 m x 20 m x 5 m draft, deep water, mass matrix and radii of gyration from
that file, rotation centre at the waterline origin), same periods and headings. Steps: solve radiation and
diffraction with Kochin functions on theta in [-0.2, 2 pi + 0.2], free-floating RAOs from the mass matrix and
Capytaine's hydrostatics, then capytaine.post_pro.far_field_mean_drift_force (Maruo / Newman far field: surge,
sway, yaw). Output per unit wave amplitude squared, nondimensionalised as WAMIT does: F / (rho g A^2 L) for forces,
M / (rho g A^2 L^2) for the yaw moment, L = ULEN = 1 m. Only the unidirectional pairs BETA1 = BETA2 are written.

Run: OMP_NUM_THREADS=1 python3 tools/capytaine/barge_drift.py   (writes data/barge/barge.8 and tests/fixtures/drift/barge-drift.json)
"""
import json
import os
import time

import numpy as np
import xarray as xr
import capytaine as cpt
from capytaine.post_pro import rao
from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

from boxes import wetted_box

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
case = json.load(open(os.path.join(ROOT, 'data', 'barge', 'barge.json')))
body_spec = case['bodies'][0]
rho, g = case['rho'], case['g']
L, B, T = body_spec['length'], body_spec['beam'], body_spec['draft']

start = time.time()
# wetted faces only (boxes.py: immersed_part() would keep the deck ON the free surface)
mesh = wetted_box((L, B, T), (0, 0, -T / 2), (30, 8, 4), 'barge')
zg = body_spec['zG']
# A lid just below the waterplane removes the irregular frequencies of the short periods.
body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=-0.01 * T), dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)), center_of_mass=(0, 0, zg), mass=body_spec['mass'], name='barge')
mass_matrix = np.array(body_spec['mass_matrix'])
body.inertia_matrix = body.add_dofs_labels_to_matrix(mass_matrix)
body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)

periods = np.array(case['periods'])
headings = np.radians(case['headings_deg'])
theta = np.linspace(-0.2, 2 * np.pi + 0.2, 400)
test_matrix = xr.Dataset(coords={
    'omega': 2 * np.pi / periods,
    'wave_direction': headings,
    'radiating_dof': list(body.dofs),
    'water_depth': [np.inf],
    'rho': [rho],
    'g': [g],
    'theta': theta,
})
solver = cpt.BEMSolver()
dataset = solver.fill_dataset(test_matrix, body, n_jobs=1)
X = rao(dataset)
drift = far_field_mean_drift_force(X, dataset)

rows = []
values = {'surge': [], 'sway': [], 'yaw': []}
for ip, period in enumerate(periods):
    for ih, beta in enumerate(headings):
        for dof, name, scale in ((1, 'surge', rho * g), (2, 'sway', rho * g), (6, 'yaw', rho * g)):
            # Select by value: Capytaine sorts its frequency axis, so index order is not the order of `periods`.
            v = drift[f'drift_force_{name}'].sel({X.dims[0]: 2 * np.pi / period}, method='nearest').isel(wave_direction_k=ih, wave_direction_l=ih).values
            value = float(np.real(v))
            values[name].append(value)
            nd = value / scale
            rows.append(f'{period:14.6E}{np.degrees(beta):11.3f}{np.degrees(beta):11.3f}{dof:6d}{abs(nd):15.6E}{(0.0 if nd >= 0 else 180.0):11.3f}{nd:15.6E}{0.0:15.6E}')
# WAMIT order: by period, then heading pair, then DOF.
with open(os.path.join(ROOT, 'data', 'barge', 'barge.8'), 'w') as f:
    f.write('\n'.join(rows) + '\n')
os.makedirs(os.path.join(ROOT, 'tests', 'fixtures', 'drift'), exist_ok=True)
with open(os.path.join(ROOT, 'tests', 'fixtures', 'drift', 'barge-drift.json'), 'w') as f:
    json.dump({
        'generator': f'capytaine {cpt.__version__} far_field_mean_drift_force (tools/capytaine/barge_drift.py)',
        'rho': rho, 'g': g, 'panels': int(mesh.nb_faces),
        'periods': periods.tolist(), 'headings_deg': case['headings_deg'],
        'units': 'N/m^2 (surge, sway), N m/m^2 (yaw), per unit wave amplitude squared, index [iPeriod * nHeadings + iHeading]',
        **values,
        'seconds': round(time.time() - start, 1),
    }, f, indent=1)
print('done', time.time() - start, 's', mesh.nb_faces, 'panels')
