import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { Rng } from '../../math/rng';
import { backwardsLegPose } from './applyBackwardsLegs';
import { bodyAxes, rampWeight } from '../sensorFrameState';
import type { Side } from '../failureEpisode';
import { JUMP_JOINTS } from '../planEpisodes';

/**
 * Failure families with their geometry drawn per event, for measuring the reliability cues on
 * shapes they were not tuned on (docs/reliability.md, "Held-out families"). The default
 * scenarios (planEpisodes.ts) keep their draws and fixtures; these families are applied to a
 * recording's reported positions afterwards (the clean scenario's noisy report plus the
 * failure's displacement of the truth), and label as corrupt every joint moved ≥ 20 mm.
 *
 *   jump      1–5 frames, 150–400 mm in any direction, one joint of the limbs or the head
 *   reversed  the knee bent the wrong way (backwardsLegPose), minimum bend 30–70°
 *   thrownBack the thigh swung 30–70° back about the hips' axis and the shin folded 60–120°
 *             behind it: knee behind the hip line, foot lifted off the floor behind the body
 *   lifted    the thigh kept, the shin folded 70–130° back: the foot lifted behind the knee
 *   crossed   the leg swung 15–30° across to the other side (knee and foot past the midline)
 * Legs episodes last 0.7–2 s (one leg, or both in 30 %), ramped in and out over 3 frames.
 *
 * Layout: positions [15×3] mm, sensor space (y up), NiTE2 joint order.
 */
export type VariedFamily = 'jump' | 'reversed' | 'thrownBack' | 'lifted' | 'crossed';

export const VARIED_FAMILIES: readonly VariedFamily[] = Object.freeze(['jump', 'reversed', 'thrownBack', 'lifted', 'crossed']);

export interface VariedEpisode {
  readonly family: VariedFamily;
  readonly start: number;
  readonly frames: number;
  /** jump: the joint and its offset (mm). */
  readonly joint: number;
  readonly offsetMm: readonly [number, number, number];
  /** legs: the sides and the two angles drawn for the event (degrees; meaning per family). */
  readonly sides: readonly Side[];
  readonly firstDegrees: number;
  readonly secondDegrees: number;
}


/**
 * Plans episodes of the given families over `frames` frames (one family drawn per episode, with
 * equal weights), with gaps of `gapSeconds`. Deterministic in the rng. Allocates the list.
 */
export function planVariedEpisodes(families: readonly VariedFamily[], rng: Rng, frames: number, fps: number, gapSeconds: readonly [number, number]): VariedEpisode[] {
  const episodes: VariedEpisode[] = [];
  let start = Math.round(rng.uniform(0.3, 1) * fps);
  while (start < frames - 1) {
    const family = rng.pick(families);
    let episode: VariedEpisode;
    if (family === 'jump') {
      const size = rng.uniform(150, 400);
      const x = rng.gaussian();
      const y = rng.gaussian();
      const z = rng.gaussian();
      const length = Math.hypot(x, y, z) || 1;
      episode = {
        family,
        start,
        frames: rng.int(1, 5),
        joint: rng.pick(JUMP_JOINTS),
        offsetMm: [(x / length) * size, (y / length) * size, (z / length) * size],
        sides: [],
        firstDegrees: 0,
        secondDegrees: 0,
      };
    } else {
      const both = rng.next() < 0.3;
      const one: Side = rng.next() < 0.5 ? 'left' : 'right';
      const ranges: Record<Exclude<VariedFamily, 'jump'>, [number, number, number, number]> = {
        reversed: [30, 70, 0, 0],
        thrownBack: [30, 70, 60, 120],
        lifted: [70, 130, 0, 0],
        crossed: [15, 30, 0, 0],
      };
      const r = ranges[family];
      episode = {
        family,
        start,
        frames: Math.max(1, Math.round(rng.uniform(0.7, 2) * fps)),
        joint: -1,
        offsetMm: [0, 0, 0],
        sides: both ? ['left', 'right'] : [one],
        firstDegrees: rng.uniform(r[0], r[1]),
        secondDegrees: rng.uniform(r[2], r[3]),
      };
    }
    const clipped = { ...episode, frames: Math.min(episode.frames, frames - episode.start) };
    episodes.push(clipped);
    start = clipped.start + clipped.frames + Math.max(1, Math.round(rng.uniform(gapSeconds[0], gapSeconds[1]) * fps));
  }
  return episodes;
}

const axes = new Float64Array(6);
const knee = new Float64Array(3);
const foot = new Float64Array(3);

/** v turned by `angle` radians about the unit axis a (Rodrigues), written into out (may alias v). */
function rotateAbout(v: readonly number[] | Float64Array, a: readonly number[], angle: number, out: Float64Array): void {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const dot = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
  const x = v[0] * c + (a[1] * v[2] - a[2] * v[1]) * s + a[0] * dot * (1 - c);
  const y = v[1] * c + (a[2] * v[0] - a[0] * v[2]) * s + a[1] * dot * (1 - c);
  const z = v[2] * c + (a[0] * v[1] - a[1] * v[0]) * s + a[2] * dot * (1 - c);
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

const thigh = new Float64Array(3);
const shin = new Float64Array(3);

/**
 * The wrong leg of one frame for a legs family (noise-free, mm): writes the knee into outKnee
 * and the foot into outFoot, from the truth positions [15×3]. Exported for the tests.
 */
export function variedLegPose(truth: Float64Array, family: Exclude<VariedFamily, 'jump'>, side: Side, firstDegrees: number, secondDegrees: number, outKnee: Float64Array, outFoot: Float64Array): void {
  if (family === 'reversed') {
    backwardsLegPose(truth, side, firstDegrees, outKnee, outFoot);
    return;
  }
  const h = (side === 'left' ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip) * 3;
  const k = (side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee) * 3;
  const f = (side === 'left' ? SENSOR_INDEX.leftFoot : SENSOR_INDEX.rightFoot) * 3;
  bodyAxes(truth, axes);
  // left = axes[0..2], forward = axes[3..5], up = (0, 1, 0).
  const left = [axes[0], axes[1], axes[2]];
  for (let c = 0; c < 3; c++) {
    thigh[c] = truth[k + c] - truth[h + c];
    shin[c] = truth[f + c] - truth[k + c];
  }
  const first = (firstDegrees * Math.PI) / 180;
  const second = (secondDegrees * Math.PI) / 180;
  // Turning about +left by a positive angle takes "down" towards "forward"; negative swings back.
  if (family === 'thrownBack') {
    rotateAbout(thigh, left, -first, thigh);
    // The shin folds behind the thigh: along the thigh, then turned further back.
    const thighLength = Math.hypot(thigh[0], thigh[1], thigh[2]);
    const shinLength = Math.hypot(shin[0], shin[1], shin[2]);
    for (let c = 0; c < 3; c++) shin[c] = (thigh[c] / thighLength) * shinLength;
    rotateAbout(shin, left, -second, shin);
  } else if (family === 'lifted') {
    const thighLength = Math.hypot(thigh[0], thigh[1], thigh[2]);
    const shinLength = Math.hypot(shin[0], shin[1], shin[2]);
    for (let c = 0; c < 3; c++) shin[c] = (thigh[c] / thighLength) * shinLength;
    rotateAbout(shin, left, -first, shin);
  } else {
    // crossed: swing the whole leg towards the other side about the forward axis.
    const towardsOther = side === 'left' ? -1 : 1;
    const forward = [axes[3], axes[4], axes[5]];
    rotateAbout(thigh, forward, towardsOther * first, thigh);
    rotateAbout(shin, forward, towardsOther * first, shin);
  }
  for (let c = 0; c < 3; c++) {
    outKnee[c] = truth[h + c] + thigh[c];
    outFoot[c] = outKnee[c] + shin[c];
  }
}

/**
 * Applies frame `index` of an episode: adds the failure's displacement of the truth to the
 * reported positions (mm), in place. `truth` and `reported` are [15×3].
 */
export function applyVariedEpisode(episode: VariedEpisode, index: number, truth: Float64Array, reported: Float64Array): void {
  if (episode.family === 'jump') {
    const p = episode.joint * 3;
    for (let c = 0; c < 3; c++) reported[p + c] += episode.offsetMm[c];
    return;
  }
  const weight = rampWeight(index, episode.frames);
  for (const side of episode.sides) {
    variedLegPose(truth, episode.family, side, episode.firstDegrees, episode.secondDegrees, knee, foot);
    const k = (side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee) * 3;
    const f = (side === 'left' ? SENSOR_INDEX.leftFoot : SENSOR_INDEX.rightFoot) * 3;
    for (let c = 0; c < 3; c++) {
      reported[k + c] += weight * (knee[c] - truth[k + c]);
      reported[f + c] += weight * (foot[c] - truth[f + c]);
    }
  }
}

