#!/usr/bin/env python3
"""Writes the project's own ship specifications (Vessel.js format) into specs/.

    python3 tools/specs/make_specs.py

barge.json   box barge 42 x 8 x 4 m with one cargo tank.
psv.json     platform supply vessel 80 x 18 x 8 m: analytic hull form (bilge radius, rising stern with an immersed
             transom, fine bow with a rising forefoot — `null` where there is no hull), tanks and deck equipment.
fpso.json    FPSO 316.5 x 56 x 23 m, box hull (as the BEM model in data/fpso), ballast condition: draft 10 m,
             KG 9.9 m (seed paper Table 1), radii of gyration from the BEM model.
suezmax.json Suezmax 264.8 x 48 x 18 m, box hull, loaded condition: draft 16.4 m, KG 10 m.

For the two box hulls the design state is solved here with the library's weight rules (Vessel.js meaning):
Watson-Gilfillan hull steel, deck plates = waterplane area x thickness x density, bulkheads = section area x
thickness x density, objects = lightweight + contentDensity x volumeCapacity x fullness with the CG mapped by
fullness. The box displaces rho L B T, so the target mass is the BEM model's mass. tests/ship/specs.test.ts checks the
resulting draft and KG with the TypeScript library.
"""
import json
import math
import os

RHO = 1025.0
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.normpath(os.path.join(HERE, '..', '..', 'specs'))


def r(v, n=6):
    return round(v, n)


def steel(cp, B, D):
    """Watson-Gilfillan hull steel (Parsons ch. 11), as src/ship/hullSteelWeight.ts; returns (kg, (x, z))."""
    K, L, T, cb, speed = cp['K'], cp['LWL_design'], cp['Draft_design'], cp['Cb_design'], cp['speed']
    E = L * (B + T) + 0.85 * L * (D - T)
    cbc = cb + (1 - cb) * (0.8 * D - T) / (3 * T)
    W = K * E ** 1.36 * (1 + 0.5 * (cbc - 0.7))
    vcg = 0.01 * D * (46.6 + 0.135 * (0.81 - cb) * (L / D) ** 2)
    if L < 120:
        vcg += 0.008 * D * (L / D - 6.5)
    fn = speed * 1852 / 3600 / math.sqrt(9.81 * L)
    lcb = 0.5 * L + (9.7 - 45 * fn) * L / 100 if fn else 0.516 * L
    return W * 1000, (lcb - 0.15 * L / 100, vcg)


def tank_base(id_, length, breadth, height, density, lightweight, fill_limit=1.0, group=None):
    """A box tank; the CG of tank + content at fullness f is at height (lw h/2 + c f h f/2) / (lw + c f)."""
    volume = length * breadth * height * fill_limit
    content = density * volume
    fs = [i / 10 for i in range(11)]
    cgs = []
    for f in fs:
        m = lightweight + content * f
        z = (lightweight * height / 2 + content * f * (height * fill_limit * f) / 2) / m if m > 0 else height / 2
        cgs.append([0, 0, r(z, 6)])
    spec = {
        'id': id_,
        'affiliations': {'group': group} if group else {},
        'boxDimensions': {'length': r(length), 'breadth': r(breadth), 'height': r(height)},
        'capabilities': {},
        'baseState': {'fullness': 0},
        'weightInformation': {
            'contentDensity': density,
            'volumeCapacity': r(volume, 4),
            'lightweight': r(lightweight, 1),
            'fullnessCGMapping': {'fullnesses': fs, 'cgs': cgs},
        },
    }
    return spec


def item_base(id_, length, breadth, height, lightweight, cg_z=None, group=None):
    return {
        'id': id_,
        'affiliations': {'group': group} if group else {},
        'boxDimensions': {'length': r(length), 'breadth': r(breadth), 'height': r(height)},
        'capabilities': {},
        'baseState': {},
        'weightInformation': {'lightweight': r(lightweight, 1), 'cg': [0, 0, r(height / 2 if cg_z is None else cg_z)]},
    }


def derived(id_, base, x, y, z, group=None, deck=''):
    aff = {'Deck': deck}
    if group:
        aff['group'] = group
    return {'id': id_, 'baseObject': base, 'affiliations': aff, 'referenceState': {'xCentre': r(x), 'yCentre': r(y), 'zBase': r(z)}}


def interp_cg(base, f):
    m = base['weightInformation']['fullnessCGMapping']
    fs, cgs = m['fullnesses'], m['cgs']
    if f <= fs[0]:
        return cgs[0][2]
    if f >= fs[-1]:
        return cgs[-1][2]
    i = 0
    while fs[i + 1] < f:
        i += 1
    mu = (f - fs[i]) / (fs[i + 1] - fs[i])
    return cgs[i][2] + mu * (cgs[i + 1][2] - cgs[i][2])


def box_hull(L, B, D):
    return {
        'attributes': {'LOA': L, 'BOA': B, 'Depth': D, 'APP': 0, 'bulb': False, 'transom': True, 'prismaticLengthRatio': 0.6},
        'halfBreadths': {'waterlines': [0, 1], 'stations': [0, 1], 'table': [[1, 1], [1, 1]]},
    }


def write(name, spec):
    with open(os.path.join(OUT, name), 'w') as fh:
        json.dump(spec, fh, indent=1)
        fh.write('\n')


# ---------------------------------------------------------------- barge
def barge():
    L, B, D = 42.0, 8.0, 4.0
    bases = [
        tank_base('CargoTank', 36.0, 7.2, 3.4, 1025, 18000, group='cargo'),
        item_base('DeckHouse', 4.0, 6.0, 2.6, 12000),
    ]
    objs = [derived('CargoTank1', 'CargoTank', 21.0, 0, 0.4, group='cargo'), derived('DeckHouse', 'DeckHouse', 2.5, 0, 4.0, deck='MainDeck')]
    return {
        'attributes': {'name': 'Box barge 42 x 8 x 4 m'},
        'designState': {
            'calculationParameters': {'LWL_design': 42, 'Draft_design': 2.5, 'Cb_design': 1, 'speed': 0, 'K': 0.032},
            'objectOverrides': {'common': {'fullness': 0.5}},
        },
        'structure': {
            'hull': box_hull(L, B, D),
            'decks': {
                'MainDeck': {'zFloor': 3.99, 'thickness': 0.01, 'xAft': 0, 'xFwd': 42, 'yCentre': 0, 'breadth': 8, 'density': 7850},
                'TankTop': {'zFloor': 0.39, 'thickness': 0.01, 'xAft': 0, 'xFwd': 42, 'yCentre': 0, 'breadth': 8, 'density': 7850},
            },
            'bulkheads': {
                'AftPeak': {'xAft': 2.99, 'thickness': 0.01, 'density': 7850},
                'ForePeak': {'xAft': 39.0, 'thickness': 0.01, 'density': 7850},
            },
        },
        'baseObjects': bases,
        'derivedObjects': objs,
    }


# ---------------------------------------------------------------- PSV hull form
def psv_half_breadth(xf, zf, L=80.0, B=18.0, D=8.0):
    """Half-breadth fraction of BOA/2 at station fraction xf and waterline fraction zf (of D), or None (no hull)."""
    z = zf * D
    # Keel line: rises towards the transom (aft 22 %) and at the forefoot (fore 8 %).
    if xf < 0.22:
        zk = 0.42 * D * (1 - xf / 0.22) ** 2
    elif xf > 0.92:
        zk = 0.30 * D * ((xf - 0.92) / 0.08) ** 1.5
    else:
        zk = 0.0
    if z < zk - 1e-9:
        return None
    # Midship section with a bilge radius of 1.8 m, measured from the local keel.
    rb = 1.8
    h = z - zk
    half = B / 2
    if h < rb:
        b = (half - rb) + math.sqrt(max(rb * rb - (rb - h) ** 2, 0.0))
    else:
        b = half
    # Stern: slightly narrower transom; bow: waterlines taper to the stem, finer near the keel.
    if xf < 0.22:
        b *= 0.86 + 0.14 * (xf / 0.22)
    if xf > 0.6:
        t = (xf - 0.6) / 0.4
        taper = 1 - t ** (1.6 + 1.2 * zf)
        b *= max(taper, 0.0)
    return min(max(b / half, 0.0), 1.0)


def psv():
    L, B, D = 80.0, 18.0, 8.0
    waterlines = [0, 0.05, 0.1, 0.15, 0.225, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1]
    stations = [i / 20 for i in range(21)]
    table = []
    for zf in waterlines:
        row = []
        for xf in stations:
            v = psv_half_breadth(xf, zf)
            row.append(None if v is None else r(v, 5))
        table.append(row)
    # Stem: no breadth at the fore end.
    for row in table:
        if row[-1] is not None:
            row[-1] = 0
    hull = {
        'attributes': {'LOA': L, 'BOA': B, 'Depth': D, 'APP': 2.0, 'bulb': False, 'transom': True, 'cstern': 0, 'prismaticLengthRatio': 0.62},
        'halfBreadths': {'waterlines': waterlines, 'stations': stations, 'table': table},
        'style': {'upperColor': 'white', 'lowerColor': 'darkred', 'opacity': 0.8},
    }
    decks = {
        'TankTop': {'zFloor': 1.2, 'thickness': 0.012, 'xAft': 8, 'xFwd': 70, 'yCentre': 0, 'breadth': 18, 'density': 7850},
        'TweenDeck': {'zFloor': 5.0, 'thickness': 0.01, 'xAft': 2, 'xFwd': 74, 'yCentre': 0, 'breadth': 18, 'density': 7850},
        'MainDeck': {'zFloor': 7.985, 'thickness': 0.015, 'xAft': 0, 'xFwd': 80, 'yCentre': 0, 'breadth': 18, 'density': 7850},
        'ForecastleDeck': {'zFloor': 10.8, 'thickness': 0.01, 'xAft': 54, 'xFwd': 78, 'yCentre': 0, 'breadth': 18, 'density': 7850},
        'BridgeDeck': {'zFloor': 13.6, 'thickness': 0.01, 'xAft': 58, 'xFwd': 72, 'yCentre': 0, 'breadth': 16, 'density': 7850},
        'WheelhouseTop': {'zFloor': 16.4, 'thickness': 0.008, 'xAft': 60, 'xFwd': 70, 'yCentre': 0, 'breadth': 14, 'density': 7850},
    }
    bulkheads = {
        'AftPeak': {'xAft': 6.0, 'thickness': 0.01, 'density': 7850},
        'EngineAft': {'xAft': 14.0, 'thickness': 0.01, 'density': 7850},
        'EngineFwd': {'xAft': 28.0, 'thickness': 0.01, 'density': 7850},
        'Hold1': {'xAft': 44.0, 'thickness': 0.01, 'density': 7850},
        'Hold2': {'xAft': 58.0, 'thickness': 0.01, 'density': 7850},
        'Collision': {'xAft': 72.0, 'thickness': 0.012, 'density': 7850},
    }
    bases = []
    objs = []

    def add_tank_pairs(prefix, group, density, xs, length, breadth, height, z, y_abs, lw_per_m3=9.0):
        key = f'{prefix}Tank{length:g}x{breadth:g}x{height:g}'
        bases.append(tank_base(key, length, breadth, height, density, lw_per_m3 * length * breadth * height, fill_limit=0.98, group=group))
        n = 0
        for x in xs:
            for side, y in (('P', y_abs), ('S', -y_abs)):
                n += 1
                objs.append(derived(f'{prefix}{n}{side}', key, x, y, z, group=group, deck='TankTop' if z >= 1.2 else ''))

    # Double-bottom and side tanks (z from the tank top / bottom plating).
    add_tank_pairs('Ballast', 'ballast tanks', 1025, [18, 24, 30, 36, 42, 48, 54], 5.6, 3.6, 1.1, 0.08, 6.0)
    add_tank_pairs('FuelOil', 'fuel tanks', 850, [31, 37], 5.6, 3.0, 1.1, 0.08, 2.2)
    add_tank_pairs('FreshWater', 'fresh water tanks', 1000, [60, 64], 3.6, 3.0, 2.4, 1.212, 2.0)
    add_tank_pairs('LiquidMud', 'mud tanks', 2200, [32, 38, 44, 50], 5.6, 3.2, 3.7, 1.212, 5.5)
    add_tank_pairs('Brine', 'brine tanks', 1300, [32, 38], 5.6, 2.6, 3.7, 1.212, 1.6)
    add_tank_pairs('BaseOil', 'base oil tanks', 850, [44, 50], 5.6, 2.6, 3.7, 1.212, 1.6)
    add_tank_pairs('DrillWater', 'drill water tanks', 1000, [56], 3.6, 3.2, 3.7, 1.212, 5.5)
    add_tank_pairs('WingBallast', 'ballast tanks', 1025, [18, 24, 30, 36, 42, 48, 54], 5.6, 1.4, 3.7, 1.212, 8.2)
    # Aft peak ballast tank (trims the ship by the stern).
    bases.append(tank_base('AftPeakTank', 5.0, 12.0, 3.2, 1025, 12000, fill_limit=0.98, group='aft peak'))
    objs.append(derived('AftPeak', 'AftPeakTank', 3.2, 0, 3.4, group='aft peak'))
    # Dry bulk silos (cement/barite) in the hold, on the centreline.
    key = 'DryBulkSilo'
    bases.append(tank_base(key, 3.0, 3.0, 3.7, 1500, 9000, fill_limit=0.95, group='dry bulk'))
    for k, x in enumerate([20.5, 23.5, 26.5]):
        objs.append(derived(f'Silo{k + 1}', key, x, 0, 1.212, group='dry bulk', deck='TankTop'))

    # Machinery and outfit.
    items = [
        ('MainEngine', 4.5, 1.8, 2.4, 60000, 'machinery'),
        ('Generator', 3.2, 1.4, 1.8, 25000, 'machinery'),
        ('HullOutfit', 6.0, 14.0, 3.0, 150000, 'outfit'),
        ('Thruster', 2.5, 2.5, 2.2, 14000, 'machinery'),
        ('Switchboard', 6.0, 1.0, 2.2, 6000, 'electrical'),
        ('AccommodationModule', 4.0, 4.0, 2.7, 35000, 'accommodation'),
        ('Container20ft', 6.06, 2.44, 2.59, 20000, 'deck cargo'),
        ('PipeBundle', 12.0, 2.5, 1.5, 120000, 'deck cargo'),
        ('DeckCrane', 3.0, 3.0, 10.0, 18000, 'deck equipment'),
        ('TuggerWinch', 1.8, 1.5, 1.4, 4000, 'deck equipment'),
        ('Capstan', 1.0, 1.0, 1.2, 1500, 'deck equipment'),
        ('Bollard', 0.6, 0.6, 0.8, 400, 'deck equipment'),
        ('AnchorWinch', 2.4, 3.0, 1.8, 9000, 'deck equipment'),
        ('RescueBoat', 6.0, 2.4, 2.0, 3200, 'lifesaving'),
        ('Liferaft', 1.5, 0.8, 0.8, 200, 'lifesaving'),
        ('FireMonitor', 0.8, 0.8, 1.6, 600, 'deck equipment'),
        ('Mast', 1.0, 1.0, 6.0, 2500, 'outfit'),
    ]
    for name, l, b, h, m, group in items:
        bases.append(item_base(name, l, b, h, m, group=group))
    place = []
    for k, (x, y) in enumerate([(19, 3.4), (19, -3.4)]):
        place.append((f'MainEngine{k + 1}', 'MainEngine', x, y, 1.212, 'machinery'))
    for k, (x, y) in enumerate([(24.5, 4.5), (24.5, -4.5), (20.5, 6.8), (20.5, -6.8)]):
        place.append((f'Generator{k + 1}', 'Generator', x, y, 1.212, 'machinery'))
    for k, (x, y, z) in enumerate([(4.5, 4.0, 1.6), (4.5, -4.0, 1.6), (69, 0, 0.5), (65, 0, 0.2), (10, 0, 1.2)]):
        place.append((f'Thruster{k + 1}', 'Thruster', x, y, z, 'machinery'))
    place.append(('Switchboard1', 'Switchboard', 26, 0, 5.01, 'electrical'))
    for k in range(12):
        if k < 8:
            x, y, z = 56 + 4 * (k // 2), (5.5 if k % 2 == 0 else -5.5), 8.0
        else:
            x, y, z = 58 + 4 * (k - 8), 0, 10.81
        place.append((f'Cabin{k + 1}', 'AccommodationModule', x, y, z, 'accommodation'))
    for k in range(8):
        place.append((f'HullOutfit{k + 1}', 'HullOutfit', 6 + 8 * k, 0, 5.01, 'outfit'))
    for k in range(24):
        row, col = divmod(k, 3)
        place.append((f'Container{k + 1}', 'Container20ft', 8 + 6.3 * row, -3.0 + 3.0 * col, 8.0, 'deck cargo'))
    for k in range(6):
        place.append((f'PipeBundle{k + 1}', 'PipeBundle', 20 + 13 * (k // 2), 6.5 if k % 2 == 0 else -6.5, 8.0, 'deck cargo'))
    place.append(('CraneAft', 'DeckCrane', 4.0, 7.0, 8.0, 'deck equipment'))
    place.append(('CraneFwd', 'DeckCrane', 52.0, -7.0, 8.0, 'deck equipment'))
    for k, (x, y) in enumerate([(46, 6.0), (46, -6.0), (49, 6.0), (49, -6.0)]):
        place.append((f'TuggerWinch{k + 1}', 'TuggerWinch', x, y, 8.0, 'deck equipment'))
    for k, (x, y) in enumerate([(3.0, 3.5), (3.0, -3.5)]):
        place.append((f'Capstan{k + 1}', 'Capstan', x, y, 8.0, 'deck equipment'))
    for k in range(8):
        place.append((f'Bollard{k + 1}', 'Bollard', 2 + 9 * (k // 2), 8.4 if k % 2 == 0 else -8.4, 8.0, 'deck equipment'))
    place.append(('AnchorWinch1', 'AnchorWinch', 75.0, 0, 10.81, 'deck equipment'))
    place.append(('RescueBoat1', 'RescueBoat', 60.0, 7.2, 10.81, 'lifesaving'))
    place.append(('RescueBoat2', 'RescueBoat', 60.0, -7.2, 10.81, 'lifesaving'))
    for k in range(4):
        place.append((f'Liferaft{k + 1}', 'Liferaft', 62 + 2 * (k // 2), 7.6 if k % 2 == 0 else -7.6, 13.61, 'lifesaving'))
    for k in range(2):
        place.append((f'FireMonitor{k + 1}', 'FireMonitor', 68.0, 3 if k == 0 else -3, 16.41, 'deck equipment'))
    place.append(('Mast1', 'Mast', 65.0, 0, 16.41, 'outfit'))
    for id_, base, x, y, z, group in place:
        objs.append(derived(id_, base, x, y, z, group=group, deck='MainDeck' if z >= 8 else 'TweenDeck'))
    return {
        'attributes': {'name': 'Platform supply vessel 80 x 18 x 8 m'},
        'designState': {
            'calculationParameters': {'LWL_design': 78, 'Draft_design': 6.2, 'Cb_design': 0.7, 'speed': 12, 'crew': 24, 'K': 0.032, 'Co': 0.3, 'tripDuration': 20},
            'objectOverrides': {
                'common': {'fullness': 0.85},
                'derivedByGroup': {'ballast tanks': {'fullness': 0.5}, 'mud tanks': {'fullness': 0.8}, 'dry bulk': {'fullness': 0.8}, 'aft peak': {'fullness': 1}},
            },
        },
        'structure': {'hull': hull, 'decks': decks, 'bulkheads': bulkheads},
        'baseObjects': bases,
        'derivedObjects': objs,
    }


# ---------------------------------------------------------------- box tankers solved for draft and KG
def solve_box(name, L, B, D, T, KG, radii, cp, decks, bulkheads, fixed_items, cargo, ballast, attributes):
    """fixed_items: list of (base, [derived]); cargo/ballast: (base, [derived]) whose fullness is solved."""
    target_mass = RHO * L * B * T
    m_steel, (x_steel, z_steel) = steel(cp, B, D)
    mass = m_steel
    mz = m_steel * z_steel
    for d in decks.values():
        a = (min(d['xFwd'], L) - max(d['xAft'], 0)) * min(d['breadth'], B)
        m = a * d['thickness'] * d['density']
        mass += m
        mz += m * (d['zFloor'] + d['thickness'] / 2)
    for bh in bulkheads.values():
        m = B * D * bh['thickness'] * bh['density']
        mass += m
        mz += m * D / 2
    for base, objs in fixed_items:
        m = base['weightInformation']['lightweight']
        cgz = base['weightInformation']['cg'][2]
        for o in objs:
            mass += m
            mz += m * (o['referenceState']['zBase'] + cgz)

    def group_weight(group, f):
        base, objs = group
        wi = base['weightInformation']
        m = wi['lightweight'] + wi['contentDensity'] * wi['volumeCapacity'] * f
        cz = interp_cg(base, f)
        return sum(m for _ in objs), sum(m * (o['referenceState']['zBase'] + cz) for o in objs)

    # Two unknowns (cargo and ballast fullness), two equations (mass, vertical moment): nested bisection.
    def residual(fc, fb):
        mc, mzc = group_weight(cargo, fc)
        mb, mzb = group_weight(ballast, fb)
        M = mass + mc + mb
        return M - target_mass, (mz + mzc + mzb) / M - KG

    def fb_for_mass(fc):
        lo, hi = 0.0, 1.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if residual(fc, mid)[0] > 0:
                hi = mid
            else:
                lo = mid
        return 0.5 * (lo + hi)

    lo, hi = 0.0, 1.0
    # more cargo (and less ballast, which sits low) raises KG
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        fb = fb_for_mass(mid)
        if residual(mid, fb)[1] > 0:
            hi = mid
        else:
            lo = mid
    fc = 0.5 * (lo + hi)
    fb = fb_for_mass(fc)
    res = residual(fc, fb)
    if not (0 < fc < 1 and 0 < fb < 1) or abs(res[0]) > 1 or abs(res[1]) > 1e-6:
        raise SystemExit(f'{name}: no load state found (cargo {fc}, ballast {fb}, residual {res})')
    # Even keel: move the tank block (cargo + ballast) so that the LCG lies at L/2, above the BEM body origin.
    mx = m_steel * x_steel
    for d in decks.values():
        a = (min(d['xFwd'], L) - max(d['xAft'], 0)) * min(d['breadth'], B)
        mx += a * d['thickness'] * d['density'] * 0.5 * (max(d['xAft'], 0) + min(d['xFwd'], L))
    for bh in bulkheads.values():
        mx += B * D * bh['thickness'] * bh['density'] * (bh['xAft'] + bh['thickness'] / 2)
    for base, objs in fixed_items:
        mx += sum(base['weightInformation']['lightweight'] * o['referenceState']['xCentre'] for o in objs)
    block_mass = 0.0
    for group, f in ((cargo, fc), (ballast, fb)):
        base, objs = group
        wi = base['weightInformation']
        m = wi['lightweight'] + wi['contentDensity'] * wi['volumeCapacity'] * f
        block_mass += m * len(objs)
        mx += sum(m * o['referenceState']['xCentre'] for o in objs)
    M = target_mass
    shift = (0.5 * L - mx / M) * M / block_mass
    for o in cargo[1] + ballast[1]:
        o['referenceState']['xCentre'] = r(o['referenceState']['xCentre'] + shift)
    state = {
        'calculationParameters': cp,
        'objectOverrides': {
            'common': {'fullness': 0},
            'derivedByGroup': {cargo[0]['affiliations']['group']: {'fullness': fc}, ballast[0]['affiliations']['group']: {'fullness': fb}},
        },
    }
    bases = [cargo[0], ballast[0]] + [b for b, _ in fixed_items]
    objs = cargo[1] + ballast[1] + [o for _, os_ in fixed_items for o in os_]
    attributes = dict(attributes)
    attributes['radiiOfGyration'] = {'kxx': radii[0], 'kyy': radii[1], 'kzz': radii[2]}
    return {
        'attributes': attributes,
        'designState': state,
        'structure': {'hull': box_hull(L, B, D), 'decks': decks, 'bulkheads': bulkheads},
        'baseObjects': bases,
        'derivedObjects': objs,
    }


def bem_radii(case):
    # The Capytaine run's mass properties, as copied into data/ (same files as the shared BEM set).
    path = os.path.join(HERE, '..', '..', 'data', case, case + '.json')
    with open(path) as fh:
        body = json.load(fh)['bodies'][0]
    return [r(v, 4) for v in body['radii_of_gyration']]


def fpso():
    L, B, D, T, KG = 316.5, 56.0, 23.0, 10.0, 9.9
    cp = {'LWL_design': L, 'Draft_design': T, 'Cb_design': 0.99, 'speed': 0, 'K': 0.032}
    decks = {
        'MainDeck': {'zFloor': 22.975, 'thickness': 0.025, 'xAft': 0, 'xFwd': L, 'yCentre': 0, 'breadth': B, 'density': 7850},
        'InnerBottom': {'zFloor': 2.98, 'thickness': 0.02, 'xAft': 20, 'xFwd': 296, 'yCentre': 0, 'breadth': B, 'density': 7850},
    }
    bulkheads = {f'TB{k}': {'xAft': 20 + 34.5 * k, 'thickness': 0.02, 'density': 7850} for k in range(9)}
    # Cargo: 8 rows x 3 tanks (wing P, centre, wing S) between the inner bottom and the main deck.
    cargo_base = tank_base('CargoTank', 34.0, 17.0, 20.0, 860, 420000, fill_limit=0.98, group='cargo tanks')
    cargo_objs = [derived(f'Cargo{i + 1}{s}', 'CargoTank', 37.25 + 34.5 * i, y, 3.0, group='cargo tanks')
                  for i in range(8) for s, y in (('P', 18.5), ('C', 0), ('S', -18.5))]
    ballast_base = tank_base('BallastTank', 34.0, 26.0, 2.98, 1025, 60000, fill_limit=1.0, group='ballast tanks')
    ballast_objs = [derived(f'Ballast{i + 1}{s}', 'BallastTank', 37.25 + 34.5 * i, y, 0.0, group='ballast tanks')
                    for i in range(8) for s, y in (('P', 14.0), ('S', -14.0))]
    topside = item_base('TopsideModule', 30.0, 40.0, 12.0, 2.5e6, cg_z=5.0, group='topsides')
    machinery = item_base('Machinery', 18.0, 40.0, 14.0, 3.0e6, cg_z=6.0, group='machinery')
    accommodation = item_base('Accommodation', 16.0, 40.0, 16.0, 2.0e6, cg_z=7.0, group='accommodation')
    turret = item_base('Turret', 16.0, 16.0, 30.0, 4.0e6, cg_z=12.0, group='mooring')
    fixed = [
        (topside, [derived(f'Topside{k + 1}', 'TopsideModule', 45 + 32 * k, 0, 23.0, group='topsides', deck='MainDeck') for k in range(8)]),
        (machinery, [derived('Machinery1', 'Machinery', 10.0, 0, 3.0, group='machinery')]),
        (accommodation, [derived('Accommodation1', 'Accommodation', 8.0, 0, 23.0, group='accommodation', deck='MainDeck')]),
        (turret, [derived('Turret1', 'Turret', 305.0, 0, 0.0, group='mooring')]),
    ]
    return solve_box('fpso', L, B, D, T, KG, bem_radii('fpso'), cp, decks, bulkheads, fixed, (cargo_base, cargo_objs), (ballast_base, ballast_objs),
                     {'name': 'FPSO 316.5 x 56 x 23 m, ballast condition (seed paper Table 1)'})


def suezmax():
    L, B, D, T, KG = 264.8, 48.0, 18.0, 16.4, 10.0
    cp = {'LWL_design': L, 'Draft_design': T, 'Cb_design': 0.99, 'speed': 15, 'K': 0.032}
    decks = {
        'MainDeck': {'zFloor': 17.98, 'thickness': 0.02, 'xAft': 0, 'xFwd': L, 'yCentre': 0, 'breadth': B, 'density': 7850},
        'InnerBottom': {'zFloor': 2.0, 'thickness': 0.018, 'xAft': 30, 'xFwd': 250, 'yCentre': 0, 'breadth': B, 'density': 7850},
    }
    bulkheads = {f'TB{k}': {'xAft': 30 + 36.6 * k, 'thickness': 0.018, 'density': 7850} for k in range(7)}
    cargo_base = tank_base('CargoTank', 36.0, 15.2, 15.98, 950, 380000, fill_limit=0.98, group='cargo tanks')
    cargo_objs = [derived(f'Cargo{i + 1}{s}', 'CargoTank', 48.3 + 36.6 * i, y, 2.018, group='cargo tanks')
                  for i in range(6) for s, y in (('P', 15.6), ('C', 0), ('S', -15.6))]
    ballast_base = tank_base('BallastTank', 36.0, 23.5, 2.0, 1025, 50000, fill_limit=1.0, group='ballast tanks')
    ballast_objs = [derived(f'Ballast{i + 1}{s}', 'BallastTank', 48.3 + 36.6 * i, y, 0.0, group='ballast tanks')
                    for i in range(6) for s, y in (('P', 12.0), ('S', -12.0))]
    machinery = item_base('Machinery', 24.0, 40.0, 14.0, 4.0e6, cg_z=6.5, group='machinery')
    accommodation = item_base('Accommodation', 14.0, 36.0, 18.0, 2.5e6, cg_z=8.0, group='accommodation')
    deck_gear = item_base('DeckPipingAndGear', 30.0, 40.0, 8.0, 2.0e6, cg_z=5.0, group='deck equipment')
    fixed = [
        (machinery, [derived('Machinery1', 'Machinery', 16.0, 0, 2.0, group='machinery')]),
        (accommodation, [derived('Accommodation1', 'Accommodation', 9.0, 0, 18.0, group='accommodation', deck='MainDeck')]),
        (deck_gear, [derived(f'DeckGear{k + 1}', 'DeckPipingAndGear', 48.3 + 36.6 * k, 0, 18.0, group='deck equipment', deck='MainDeck') for k in range(7)]),
    ]
    return solve_box('suezmax', L, B, D, T, KG, bem_radii('suezmax'), cp, decks, bulkheads, fixed, (cargo_base, cargo_objs), (ballast_base, ballast_objs),
                     {'name': 'Suezmax tanker 264.8 x 48 x 18 m, loaded condition (seed paper Table 1)'})


if __name__ == '__main__':
    os.makedirs(OUT, exist_ok=True)
    write('barge.json', barge())
    write('psv.json', psv())
    write('fpso.json', fpso())
    write('suezmax.json', suezmax())
