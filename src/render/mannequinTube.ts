/**
 * Rounded, tapered tubes for the default mannequin: the one shape every body part is made of.
 *
 * A tube runs along a straight axis. Its cross-section at a distance `s` (metres) along the axis
 * is a superellipse with half-widths `ru` (along `u`) and `rv` (along `v = axis × u`), whose
 * centre may be offset by `cu`, `cv`. The half-widths are given at a few stations and
 * interpolated with a monotone cubic, so bulges stay where the stations put them and the profile
 * never overshoots. Both ends close with quarter-ellipse caps and a single pole vertex, and the
 * ring seam shares its vertices, so normals computed from the faces are smooth everywhere.
 *
 * Pure data: no three.js objects, no DOM. Used by tools/build-avatar.ts.
 */

/** One cross-section of a tube profile. Lengths in metres. */
export interface TubeStation {
  /** Distance along the axis from the tube origin. */
  readonly s: number;
  /** Half-width along u. */
  readonly ru: number;
  /** Half-width along v. */
  readonly rv: number;
  /** Centre offset along u (default 0). */
  readonly cu?: number;
  /** Centre offset along v (default 0). */
  readonly cv?: number;
}

/** Skin weights of one vertex: pairs of (canonical bone index, weight), any order, any sum > 0. */
export type VertexWeights = ReadonlyArray<readonly [bone: number, weight: number]>;

export interface TubeSpec {
  /** World position of s = 0, metres. */
  readonly origin: readonly [number, number, number];
  /** Unit axis direction. */
  readonly axis: readonly [number, number, number];
  /** Unit direction perpendicular to the axis; v = axis × u completes a right-handed frame. */
  readonly u: readonly [number, number, number];
  /** Stations with strictly increasing `s` (one station makes an ellipsoid from the two caps). */
  readonly stations: readonly TubeStation[];
  /** Vertices around each ring. */
  readonly radial: number;
  /** Rings between the first and the last station (inclusive of both). */
  readonly rings: number;
  /** Length of the rounded cap before the first station, metres. */
  readonly capStart: number;
  /** Length of the rounded cap after the last station, metres. */
  readonly capEnd: number;
  /** Rings in each cap, not counting the pole. */
  readonly capRings: number;
  /** Superellipse exponent of the cross-section: 2 is an ellipse, larger is boxier. */
  readonly exponent?: number;
  /** Optional reshaping of each world-space vertex (e.g. flattening a sole); writes into `p`. */
  readonly deform?: (p: [number, number, number]) => void;
  /** Skin weights of a world-space rest position; `s` is its distance along the axis. */
  readonly weights: (p: readonly [number, number, number], s: number) => VertexWeights;
}

/** An indexed triangle mesh in world space with per-vertex skin weights. */
export interface TubeMesh {
  /** [n×3] metres. */
  readonly positions: number[];
  /** [m×3] counter-clockwise seen from outside. */
  readonly indices: number[];
  /** One entry per vertex. */
  readonly weights: VertexWeights[];
}

/** Monotone cubic (Fritsch–Carlson) interpolation of `values` at knots `xs`, evaluated at `x`. */
export function monotoneCubic(xs: readonly number[], values: readonly number[], x: number): number {
  const n = xs.length;
  if (n === 1 || x <= xs[0]) return values[0];
  if (x >= xs[n - 1]) return values[n - 1];
  let k = 0;
  while (x > xs[k + 1]) k++;
  const slope = (i: number): number => (values[i + 1] - values[i]) / (xs[i + 1] - xs[i]);
  const tangent = (i: number): number => {
    if (i === 0) return slope(0);
    if (i === n - 1) return slope(n - 2);
    const a = slope(i - 1);
    const b = slope(i);
    // Flat at local extrema keeps bulges from overshooting; harmonic mean elsewhere.
    return a * b <= 0 ? 0 : (2 * a * b) / (a + b);
  };
  const h = xs[k + 1] - xs[k];
  const t = (x - xs[k]) / h;
  const t2 = t * t;
  const t3 = t2 * t;
  return (
    (2 * t3 - 3 * t2 + 1) * values[k] +
    (t3 - 2 * t2 + t) * h * tangent(k) +
    (-2 * t3 + 3 * t2) * values[k + 1] +
    (t3 - t2) * h * tangent(k + 1)
  );
}

/** Signed power that keeps the sign of `value`. */
function signedPow(value: number, exponent: number): number {
  return Math.sign(value) * Math.pow(Math.abs(value), exponent);
}

/** Builds the triangle mesh of a tube. Allocates; build-time only. */
export function buildTube(spec: TubeSpec): TubeMesh {
  const [ax, ay, az] = spec.axis;
  const [ux, uy, uz] = spec.u;
  // v = axis × u
  const vx = ay * uz - az * uy;
  const vy = az * ux - ax * uz;
  const vz = ax * uy - ay * ux;
  const stations = spec.stations;
  const xs = stations.map((st) => st.s);
  const profile = (s: number): [number, number, number, number] => [
    monotoneCubic(xs, stations.map((st) => st.ru), s),
    monotoneCubic(xs, stations.map((st) => st.rv), s),
    monotoneCubic(xs, stations.map((st) => st.cu ?? 0), s),
    monotoneCubic(xs, stations.map((st) => st.cv ?? 0), s),
  ];
  const shapeExponent = 2 / (spec.exponent ?? 2);

  // Ring list: (s, scale of the half-widths); caps follow a quarter ellipse.
  const ringList: Array<[number, number, number]> = []; // [s where the profile is read, s of the ring, radius scale]
  const first = xs[0];
  const last = xs[xs.length - 1];
  for (let k = spec.capRings; k >= 1; k--) {
    const theta = (k / (spec.capRings + 1)) * (Math.PI / 2);
    ringList.push([first, first - spec.capStart * Math.sin(theta), Math.cos(theta)]);
  }
  const bodyRings = xs.length === 1 ? 1 : Math.max(2, spec.rings);
  for (let k = 0; k < bodyRings; k++) {
    const s = bodyRings === 1 ? first : first + ((last - first) * k) / (bodyRings - 1);
    ringList.push([s, s, 1]);
  }
  for (let k = 1; k <= spec.capRings; k++) {
    const theta = (k / (spec.capRings + 1)) * (Math.PI / 2);
    ringList.push([last, last + spec.capEnd * Math.sin(theta), Math.cos(theta)]);
  }

  const positions: number[] = [];
  const weights: VertexWeights[] = [];
  const point: [number, number, number] = [0, 0, 0];
  const emit = (s: number, du: number, dv: number): void => {
    point[0] = spec.origin[0] + ax * s + ux * du + vx * dv;
    point[1] = spec.origin[1] + ay * s + uy * du + vy * dv;
    point[2] = spec.origin[2] + az * s + uz * du + vz * dv;
    spec.deform?.(point);
    positions.push(point[0], point[1], point[2]);
    weights.push(spec.weights(point, s));
  };

  const [, , cu0, cv0] = profile(first);
  emit(first - spec.capStart, cu0, cv0); // start pole
  for (const [profileS, s, scale] of ringList) {
    const [ru, rv, cu, cv] = profile(profileS);
    for (let j = 0; j < spec.radial; j++) {
      const phi = (2 * Math.PI * j) / spec.radial;
      emit(s, cu + ru * scale * signedPow(Math.cos(phi), shapeExponent), cv + rv * scale * signedPow(Math.sin(phi), shapeExponent));
    }
  }
  const [, , cu1, cv1] = profile(last);
  emit(last + spec.capEnd, cu1, cv1); // end pole

  const indices: number[] = [];
  const ringStart = (ring: number): number => 1 + ring * spec.radial;
  const ringCount = ringList.length;
  for (let j = 0; j < spec.radial; j++) {
    const next = (j + 1) % spec.radial;
    indices.push(0, ringStart(0) + next, ringStart(0) + j);
  }
  for (let ring = 0; ring + 1 < ringCount; ring++) {
    const a0 = ringStart(ring);
    const b0 = ringStart(ring + 1);
    for (let j = 0; j < spec.radial; j++) {
      const next = (j + 1) % spec.radial;
      indices.push(a0 + j, a0 + next, b0 + j);
      indices.push(a0 + next, b0 + next, b0 + j);
    }
  }
  const endPole = positions.length / 3 - 1;
  const lastRing = ringStart(ringCount - 1);
  for (let j = 0; j < spec.radial; j++) {
    const next = (j + 1) % spec.radial;
    indices.push(endPole, lastRing + j, lastRing + next);
  }
  return { positions, indices, weights };
}

/**
 * Weights along a chain of bones laid out on one axis: `joints[k].at` is where bone
 * `joints[k].bone` starts (the first entry covers everything before the second). Around each
 * joint the weight moves from the parent to the child over ±`halfWidth` with a smoothstep, so
 * the skin bends smoothly instead of folding like a rigid box.
 */
export function chainWeights(s: number, joints: ReadonlyArray<{ readonly at: number; readonly bone: number; readonly halfWidth: number }>): VertexWeights {
  for (let k = 1; k < joints.length; k++) {
    const joint = joints[k];
    if (s < joint.at + joint.halfWidth) {
      const t = smoothstep(joint.at - joint.halfWidth, joint.at + joint.halfWidth, s);
      if (t <= 0) return [[joints[k - 1].bone, 1]];
      return [
        [joints[k - 1].bone, 1 - t],
        [joint.bone, t],
      ];
    }
  }
  return [[joints[joints.length - 1].bone, 1]];
}

/** Hermite smoothstep of x between edges a < b, clamped to [0, 1]. */
export function smoothstep(a: number, b: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
}
