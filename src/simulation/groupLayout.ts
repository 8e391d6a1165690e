import type { Rng } from '../math/rng';
import type { SensorPlacement } from './placement';

/** Most people one recording simulates (NiTE2 tracks up to six users). */
export const MAX_PEOPLE = 6;

/**
 * Where several simulated people stand: side by side along sensor x, neighbours alternately in
 * a front and a back row, so that each one's neighbours are at another depth and a person who
 * moves sideways passes in front of or behind the next one. The first person keeps the drawn
 * (or given) distance; the group is centred on the drawn x offset; the sensor height is the
 * same for everyone (one sensor).
 */
export const GROUP_LAYOUT = Object.freeze({
  /** Gap between neighbours' hips along x, metres (drawn per gap). */
  spacingMetres: [0.8, 1.0] as const,
  /** Depth between the rows, metres (drawn per person of the second row). */
  rowDepthMetres: [0.4, 0.8] as const,
  /** Extra depth per person after the first, ±metres, so no two people share a depth. */
  depthJitterMetres: 0.1,
  /** The second row goes behind the first unless that puts it farther than this, metres; then in front. */
  farthestMetres: 4.5,
});

/**
 * Placements of `count` people (index 0 is the first person, at `first`'s distance). Draws
 * nothing for one person, so one-person recordings are what they were; otherwise count − 1 gaps,
 * then per person after the first a row depth (odd indices) and a jitter, in that order.
 */
export function chooseGroupLayout(rng: Rng, first: SensorPlacement, count: number): SensorPlacement[] {
  if (count === 1) return [first];
  const x: number[] = [0];
  for (let person = 1; person < count; person++) x.push(x[person - 1] + rng.uniform(GROUP_LAYOUT.spacingMetres[0], GROUP_LAYOUT.spacingMetres[1]));
  const centre = x[count - 1] / 2;
  const behind = first.distanceMetres + GROUP_LAYOUT.rowDepthMetres[1] + GROUP_LAYOUT.depthJitterMetres <= GROUP_LAYOUT.farthestMetres;
  const placements: SensorPlacement[] = [];
  for (let person = 0; person < count; person++) {
    let distanceMetres = first.distanceMetres;
    if (person % 2 === 1) distanceMetres += (behind ? 1 : -1) * rng.uniform(GROUP_LAYOUT.rowDepthMetres[0], GROUP_LAYOUT.rowDepthMetres[1]);
    if (person > 0) distanceMetres += rng.uniform(-GROUP_LAYOUT.depthJitterMetres, GROUP_LAYOUT.depthJitterMetres);
    placements.push({ distanceMetres, lateralMetres: first.lateralMetres + x[person] - centre, sensorHeightMetres: first.sensorHeightMetres });
  }
  return placements;
}
