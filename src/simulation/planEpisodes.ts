import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { LIMBS, LIMB_JOINTS, type FailureEpisode, type FailureKind, type Limb, type Side } from './failureEpisode';
import type { Rng } from '../math/rng';
import type { ScenarioName } from './scenarios';
import type { TruthPoses } from './truthPoses';

/**
 * Failure timelines. Episodes never overlap: after each one comes a gap drawn from the
 * scenario's range (divided by `rate`). Lengths and magnitudes:
 *   occlusion       1–3 s; drift of an inferred limb 60–150 mm/s in a random direction
 *   long occlusion  3–5 s, lost (pc 0) only
 *   interference    1–2 s; elbow pulled too in half of the episodes; only where the true hand
 *                   is ≥ 25 cm from its hip and the torso (else it would not be an error)
 *   backwards legs  0.7–2 s; one leg (70%) or both; wrong-way bend at least 30–50°
 *   jump            2–6 frames; 20–40 cm in a random direction; hands and feet most often
 *   swap            0.3–1 s; arms (60%) or legs; only where the two ends are ≥ 15 cm apart
 * Gaps: occlusion 1–3 s, long occlusion 1–2 s, interference 1–3 s, backwards legs 1–2.5 s,
 * jumps 0.4–1.5 s, swap 1–2.5 s, mixed 3–8 s (mean episode ~1 s: ~15% of frames corrupted).
 */
export interface PlanContext {
  readonly fps: number;
  readonly truth: TruthPoses;
  /** Episode frequency factor: gaps are divided by it (1 = the rates above). */
  readonly rate: number;
}

interface Timeline {
  readonly firstSeconds: readonly [number, number];
  readonly gapSeconds: readonly [number, number];
}

const TIMELINES: Readonly<Record<Exclude<ScenarioName, 'clean' | 'privacy'>, Timeline>> = {
  'privacy-arm-failures': { firstSeconds: [0.5, 2], gapSeconds: [2, 6] },
  occlusion: { firstSeconds: [0.3, 1], gapSeconds: [1, 3] },
  'long-occlusion': { firstSeconds: [0.5, 1], gapSeconds: [1, 2] },
  interference: { firstSeconds: [0.3, 1], gapSeconds: [1, 3] },
  'backwards-legs': { firstSeconds: [0.3, 1], gapSeconds: [1, 2.5] },
  jumps: { firstSeconds: [0.2, 0.6], gapSeconds: [0.4, 1.5] },
  swap: { firstSeconds: [0.3, 1], gapSeconds: [1, 2.5] },
  mixed: { firstSeconds: [0.5, 2.5], gapSeconds: [3, 8] },
};

const MIXED_KINDS: readonly FailureKind[] = ['jump', 'occlusion', 'interference', 'backwardsLegs', 'swap'];
const MIXED_WEIGHTS: readonly number[] = [0.35, 0.2, 0.15, 0.15, 0.15];
/** privacy-arm-failures: the failures that touch the joints privacy sends (arms and head). */
const ARM_KINDS: readonly FailureKind[] = ['jump', 'occlusion', 'interference', 'swap'];
const ARM_WEIGHTS: readonly number[] = [0.35, 0.25, 0.25, 0.15];
const ARM_LIMBS: readonly Limb[] = Object.freeze(['leftArm', 'rightArm']);

/** Joints a jump may move (the torso, neck, shoulders and hips are steadier in a tracker). */
export const JUMP_JOINTS: readonly number[] = [
  SENSOR_INDEX.head,
  SENSOR_INDEX.leftElbow,
  SENSOR_INDEX.rightElbow,
  SENSOR_INDEX.leftHand,
  SENSOR_INDEX.rightHand,
  SENSOR_INDEX.leftKnee,
  SENSOR_INDEX.rightKnee,
  SENSOR_INDEX.leftFoot,
  SENSOR_INDEX.rightFoot,
];
const JUMP_WEIGHTS: readonly number[] = [1, 1, 1, 2, 2, 1, 1, 1.5, 1.5];
/** The jump joints privacy sends (head, elbows, hands), with their weights. */
const ARM_JUMP_JOINTS: readonly number[] = JUMP_JOINTS.slice(0, 5);
const ARM_JUMP_WEIGHTS: readonly number[] = JUMP_WEIGHTS.slice(0, 5);

/** How far ahead (seconds) a constrained episode may be moved to find a frame where it is an error. */
const SEARCH_SECONDS = 2;
const SEARCH_STEP_FRAMES = 3;

/** Plans the failure episodes of a scenario over `truth.frames` frames. Allocates the list. */
export function planEpisodes(scenario: ScenarioName, rng: Rng, context: PlanContext): FailureEpisode[] {
  if (scenario === 'clean' || scenario === 'privacy') return [];
  const timeline = TIMELINES[scenario];
  const { fps, truth, rate } = context;
  const frames = truth.frames;
  // Per-recording choices, drawn first so that they do not depend on the timeline.
  const occludedLimb: Limb = scenario === 'long-occlusion' ? rng.pick<Limb>(['leftArm', 'rightArm']) : rng.pick(LIMBS);
  const arms = scenario === 'privacy-arm-failures';
  let nextVariant: 'lost' | 'inferred' = rng.next() < 0.5 ? 'lost' : 'inferred';

  const seconds = (range: readonly [number, number]): number => Math.max(1, Math.round(rng.uniform(range[0], range[1]) * fps));
  const episodes: FailureEpisode[] = [];
  let start = Math.round(rng.uniform(timeline.firstSeconds[0], timeline.firstSeconds[1]) * fps);
  while (start < frames - 1) {
    const kind: FailureKind = arms ? rng.pick(ARM_KINDS, ARM_WEIGHTS) : scenario === 'mixed' ? rng.pick(MIXED_KINDS, MIXED_WEIGHTS) : KIND_OF[scenario];
    let episode: FailureEpisode | null = null;
    switch (kind) {
      case 'occlusion': {
        const long = scenario === 'long-occlusion';
        const length = seconds(long ? [3, 5] : [1, 3]);
        const variant = long ? 'lost' : scenario === 'mixed' || arms ? (rng.next() < 0.5 ? 'lost' : 'inferred') : nextVariant;
        nextVariant = nextVariant === 'lost' ? 'inferred' : 'lost';
        const limb = arms ? rng.pick(ARM_LIMBS) : scenario === 'mixed' ? rng.pick(LIMBS) : occludedLimb;
        const speed = rng.uniform(60, 150);
        const direction = randomDirection(rng);
        episode = { kind, start, frames: length, limb, variant, driftMmPerSecond: [direction[0] * speed, direction[1] * speed, direction[2] * speed] };
        break;
      }
      case 'interference': {
        const length = seconds([1, 2]);
        const side: Side = rng.next() < 0.5 ? 'left' : 'right';
        const includeElbow = rng.next() < 0.5;
        const found = findStart(start, length, frames, fps, (f) => handFarFromBody(truth, f, side));
        if (found !== null) episode = { kind, start: found, frames: length, side, includeElbow };
        break;
      }
      case 'backwardsLegs': {
        const length = seconds([0.7, 2]);
        const both = rng.next() < 0.3;
        const one: Side = rng.next() < 0.5 ? 'left' : 'right';
        episode = { kind, start, frames: length, sides: both ? ['left', 'right'] : [one], minimumBendDegrees: rng.uniform(30, 50) };
        break;
      }
      case 'jump': {
        const length = rng.int(2, 6);
        const joint = arms ? rng.pick(ARM_JUMP_JOINTS, ARM_JUMP_WEIGHTS) : rng.pick(JUMP_JOINTS, JUMP_WEIGHTS);
        const size = rng.uniform(200, 400);
        const direction = randomDirection(rng);
        episode = { kind, start, frames: length, joint, offsetMm: [direction[0] * size, direction[1] * size, direction[2] * size] };
        break;
      }
      case 'swap': {
        const length = seconds([0.3, 1]);
        const pair = arms || rng.next() < 0.6 ? 'arms' : 'legs';
        const found = findStart(start, length, frames, fps, (f) => endsApart(truth, f, pair));
        if (found !== null) episode = { kind, start: found, frames: length, pair };
        break;
      }
    }
    const gap = Math.max(1, Math.round((rng.uniform(timeline.gapSeconds[0], timeline.gapSeconds[1]) / rate) * fps));
    if (episode === null) {
      start += Math.round(SEARCH_SECONDS * fps) + gap;
      continue;
    }
    const clipped: FailureEpisode = { ...episode, frames: Math.min(episode.frames, frames - episode.start) };
    episodes.push(clipped);
    start = clipped.start + clipped.frames + gap;
  }
  return episodes;
}

const KIND_OF: Readonly<Record<Exclude<ScenarioName, 'clean' | 'privacy' | 'mixed' | 'privacy-arm-failures'>, FailureKind>> = {
  occlusion: 'occlusion',
  'long-occlusion': 'occlusion',
  interference: 'interference',
  'backwards-legs': 'backwardsLegs',
  jumps: 'jump',
  swap: 'swap',
};

/** A uniformly distributed unit vector (three draws). */
export function randomDirection(rng: Rng): [number, number, number] {
  const x = rng.gaussian();
  const y = rng.gaussian();
  const z = rng.gaussian();
  const length = Math.hypot(x, y, z) || 1;
  return [x / length, y / length, z / length];
}

/** The first start in [start, start + SEARCH_SECONDS] where `valid` holds at the episode's start and middle. */
function findStart(start: number, length: number, frames: number, fps: number, valid: (frame: number) => boolean): number | null {
  const last = Math.min(frames - 1, start + Math.round(SEARCH_SECONDS * fps));
  for (let candidate = start; candidate <= last; candidate += SEARCH_STEP_FRAMES) {
    const middle = Math.min(frames - 1, candidate + Math.floor(length / 2));
    if (valid(candidate) && valid(middle)) return candidate;
  }
  return null;
}

function distance(truth: TruthPoses, frame: number, a: number, b: number): number {
  const p = truth.positions;
  const o = frame * SENSOR_JOINT_COUNT * 3;
  return Math.hypot(p[o + a * 3] - p[o + b * 3], p[o + a * 3 + 1] - p[o + b * 3 + 1], p[o + a * 3 + 2] - p[o + b * 3 + 2]);
}

/** Interference is only an error where the true hand is away from the body: ≥ 25 cm from its hip and the torso. */
function handFarFromBody(truth: TruthPoses, frame: number, side: Side): boolean {
  const hand = side === 'left' ? SENSOR_INDEX.leftHand : SENSOR_INDEX.rightHand;
  const hip = side === 'left' ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip;
  return distance(truth, frame, hand, hip) >= 250 && distance(truth, frame, hand, SENSOR_INDEX.torso) >= 250;
}

/** A swap is only an error where the two limbs' ends are ≥ 15 cm apart. */
function endsApart(truth: TruthPoses, frame: number, pair: 'arms' | 'legs'): boolean {
  const left = pair === 'arms' ? LIMB_JOINTS.leftArm.end : LIMB_JOINTS.leftLeg.end;
  const right = pair === 'arms' ? LIMB_JOINTS.rightArm.end : LIMB_JOINTS.rightLeg.end;
  return distance(truth, frame, left, right) >= 150;
}
