/**
 * The shape of a solved catenary in the line plane (x from the anchor towards the fairlead, z up from the anchor):
 * the point at unstretched arc length s, profile by profile (Jonkman 2007, eqs. 2-1/2-2 and 2-3/2-4 along the line).
 */
import { asinhDifference } from './equations.js';
import type { CatenaryProfile } from './input.js';

/** What the shape of a solved line depends on (a `CatenarySolution` is one). Lengths m, forces N. */
export interface CatenaryShape {
  /** Shape of the line. */
  profileType: CatenaryProfile;
  /** Horizontal tension at the fairlead H [N]. */
  fairleadHorizontal: number;
  /** Vertical tension at the anchor [N]. */
  anchorVertical: number;
  /** Unstretched length resting on the seabed [m]. */
  lengthOnSeabed: number;
  /** Horizontal anchor–fairlead distance [m]. */
  horizontalSpan: number;
  /** Fairlead height above the anchor [m]. */
  verticalSpan: number;
  /** Unstretched line length [m]. */
  length: number;
  /** Axial stiffness EA [N] (Infinity: inextensible). */
  ea: number;
  /** Weight in water per metre [N/m]. */
  weight: number;
  /** Seabed friction coefficient [-]. */
  seabedFriction: number;
}

function inverseEa(line: Readonly<CatenaryShape>): number {
  return line.ea === Infinity ? 0 : 1 / line.ea;
}

/** Position along the line plane of the point at unstretched arc length s from the anchor [m]. */
export function catenaryXAt(line: Readonly<CatenaryShape>, s: number): number {
  const { fairleadHorizontal: h, weight: w } = line;
  const invEa = inverseEa(line);
  switch (line.profileType) {
    case 'slack':
      if (w === 0) return (line.horizontalSpan * s) / line.length;
      if (s <= line.lengthOnSeabed) return line.lengthOnSeabed > 0 ? (line.horizontalSpan * s) / line.lengthOnSeabed : 0;
      return line.horizontalSpan;
    case 'vertical':
      return (line.horizontalSpan * s) / line.length;
    case 'seabed':
      return s + seabedStretch(line, s);
    case 'touchdown':
    case 'touchdown-friction': {
      const lb = line.lengthOnSeabed;
      if (s <= lb) return s + seabedStretch(line, s);
      const sigma = s - lb;
      return lb + seabedStretch(line, lb) + (h / w) * Math.asinh((w * sigma) / h) + h * sigma * invEa;
    }
    case 'suspended':
    case 'taut': {
      if (w === 0) return (line.horizontalSpan * s) / line.length;
      const va = line.anchorVertical;
      return (h / w) * asinhDifference(va + w * s, va, h, w * s) + h * s * invEa;
    }
  }
}

/** Height above the anchor of the point at unstretched arc length s from the anchor [m]. */
export function catenaryZAt(line: Readonly<CatenaryShape>, s: number): number {
  const { fairleadHorizontal: h, weight: w } = line;
  const invEa = inverseEa(line);
  switch (line.profileType) {
    case 'slack': {
      if (w === 0) return (line.verticalSpan * s) / line.length;
      const sigma = s - line.lengthOnSeabed;
      return sigma <= 0 ? 0 : sigma + 0.5 * w * sigma * sigma * invEa;
    }
    case 'seabed':
      return 0;
    case 'vertical':
      return s + (line.anchorVertical * s + 0.5 * w * s * s) * invEa;
    case 'touchdown':
    case 'touchdown-friction': {
      const sigma = s - line.lengthOnSeabed;
      if (sigma <= 0) return 0;
      const v = w * sigma;
      return (v * v) / (w * (Math.sqrt(h * h + v * v) + h)) + 0.5 * w * sigma * sigma * invEa;
    }
    case 'suspended':
    case 'taut': {
      if (w === 0) return (line.verticalSpan * s) / line.length;
      const va = line.anchorVertical;
      const vs = va + w * s;
      const sa = Math.sqrt(h * h + vs * vs);
      const sb = Math.sqrt(h * h + va * va);
      return (w * s * (vs + va)) / (w * (sa + sb)) + (va * s + 0.5 * w * s * s) * invEa;
    }
  }
}

/** Elastic stretch ∫₀ˢ T/EA of the seabed part up to unstretched arc length s, with friction [m]. */
function seabedStretch(line: Readonly<CatenaryShape>, s: number): number {
  const invEa = inverseEa(line);
  if (invEa === 0) return 0;
  const h = line.fairleadHorizontal;
  const cbw = line.seabedFriction * line.weight;
  const lb = line.lengthOnSeabed;
  if (cbw === 0) return h * s * invEa;
  // Tension T(t) = max(H − cb w (lb − t), 0): zero up to t0, then rising linearly to H at the touchdown point.
  const t0 = Math.max(lb - h / cbw, 0);
  if (s <= t0) return 0;
  return ((h - cbw * lb) * (s - t0) + 0.5 * cbw * (s * s - t0 * t0)) * invEa;
}
