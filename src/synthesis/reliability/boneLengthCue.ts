import { BONE_COUNT, REST_OFFSETS } from '../../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT, type SensorJointName } from '../../skeleton/sensorJoints';
import { jointNoiseSigma } from './depthNoise';
import { RobustRunningMean } from './robustRunningMean';

/**
 * Cue (c), pose constraints on lengths: the distance between two joints joined by bone (or by a
 * rigid part of the trunk) is the person's, whatever the pose. A joint the tracker put in the
 * wrong place (a jump, an arm pulled onto the hip, a left/right swap) stretches or shortens
 * the edges it belongs to. Each edge's length is learned online from frames where both of its
 * joints were reliable (RobustRunningMean); an edge fails when its length leaves the band the
 * stored motion allows (trunk edges bend with the spine and the head) widened by a relative
 * tolerance and by the depth noise at the person's distance.
 */
interface EdgeSpec {
  readonly a: SensorJointName;
  readonly b: SensorJointName;
  /** Natural variation of the length with the pose, fraction below and above its mean (CMU mocap, docs/reliability.md). */
  readonly below: number;
  readonly above: number;
}

const EDGE_SPECS: readonly EdgeSpec[] = [
  { a: 'neck', b: 'head', below: 0.15, above: 0.03 },
  { a: 'torso', b: 'neck', below: 0.03, above: 0.03 },
  { a: 'neck', b: 'leftShoulder', below: 0.03, above: 0.01 },
  { a: 'neck', b: 'rightShoulder', below: 0.03, above: 0.01 },
  { a: 'leftShoulder', b: 'rightShoulder', below: 0.06, above: 0.01 },
  { a: 'torso', b: 'leftShoulder', below: 0.07, above: 0.07 },
  { a: 'torso', b: 'rightShoulder', below: 0.07, above: 0.07 },
  { a: 'leftShoulder', b: 'leftElbow', below: 0, above: 0 },
  { a: 'rightShoulder', b: 'rightElbow', below: 0, above: 0 },
  { a: 'leftElbow', b: 'leftHand', below: 0, above: 0 },
  { a: 'rightElbow', b: 'rightHand', below: 0, above: 0 },
  { a: 'torso', b: 'leftHip', below: 0.12, above: 0.02 },
  { a: 'torso', b: 'rightHip', below: 0.12, above: 0.02 },
  { a: 'leftHip', b: 'rightHip', below: 0, above: 0 },
  { a: 'leftHip', b: 'leftKnee', below: 0, above: 0 },
  { a: 'rightHip', b: 'rightKnee', below: 0, above: 0 },
  { a: 'leftKnee', b: 'leftFoot', below: 0, above: 0 },
  { a: 'rightKnee', b: 'rightFoot', below: 0, above: 0 },
];

/** Number of length edges (E). */
export const EDGE_COUNT = EDGE_SPECS.length;
/** [E×2] sensor joints of each edge. */
export const EDGE_JOINTS: Int8Array = Int8Array.from(EDGE_SPECS.flatMap((edge) => [SENSOR_INDEX[edge.a], SENSOR_INDEX[edge.b]]));
/** [E×2] natural variation below / above the mean, fractions. */
export const EDGE_BAND: Float32Array = Float32Array.from(EDGE_SPECS.flatMap((edge) => [edge.below, edge.above]));
/** Edge names "a–b", for the overlay and the docs. */
export const EDGE_NAMES: readonly string[] = EDGE_SPECS.map((edge) => `${edge.a}–${edge.b}`);

/** Extra relative tolerance while an edge's length is still the canonical guess (before warm-up). */
export const UNLEARNED_TOLERANCE = 0.3;

/** Canonical edge lengths (m) on the rest pose with canonical proportions. */
export const CANONICAL_EDGE_LENGTHS: Float32Array = (() => {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let bone = 0; bone < BONE_COUNT; bone++) rotations[bone * 4 + 3] = 1;
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  forwardKinematics(rotations, [0, 1, 0], REST_OFFSETS, positions, world);
  sensorJointPositions(positions, world, joints);
  return Float32Array.from({ length: EDGE_COUNT }, (_, e) => distance(joints, EDGE_JOINTS[e * 2], EDGE_JOINTS[e * 2 + 1]));
})();

function distance(positions: ArrayLike<number>, a: number, b: number): number {
  return Math.hypot(positions[a * 3] - positions[b * 3], positions[a * 3 + 1] - positions[b * 3 + 1], positions[a * 3 + 2] - positions[b * 3 + 2]);
}

/**
 * Learning of the edge lengths: the sensor noise is correlated over ~0.15 s, so the warm-up
 * spans a second (30 frames) and the estimate then follows at 5 % per frame; samples more than
 * 10 % off the estimate are ignored, and 3 s of them in a row restart the warm-up.
 */
export const EDGE_WARM_UP_SAMPLES = 30;
export const EDGE_LEARNING_RATE = 0.05;
export const EDGE_OUTLIER_FRACTION = 0.1;
export const EDGE_RESTART_AFTER = 90;

/** Learned edge lengths (metres), one RobustRunningMean slot per edge. */
export class EdgeLengths {
  readonly estimates = new RobustRunningMean(EDGE_COUNT, { warmUpSamples: EDGE_WARM_UP_SAMPLES, rate: EDGE_LEARNING_RATE, outlierFraction: EDGE_OUTLIER_FRACTION, restartAfter: EDGE_RESTART_AFTER });

  reset(): void {
    this.estimates.reset();
  }

  /** The learned length of edge e, or the canonical guess for a person of size `scale`. */
  current(e: number, scale: number): number {
    return this.estimates.ready[e] === 1 ? this.estimates.values[e] : CANONICAL_EDGE_LENGTHS[e] * scale;
  }

  /** Learns from the edges whose two joints are both reliable. */
  learn(positions: Float32Array, reliable: Uint8Array, scale: number): void {
    for (let e = 0; e < EDGE_COUNT; e++) {
      const a = EDGE_JOINTS[e * 2];
      const b = EDGE_JOINTS[e * 2 + 1];
      if (reliable[a] !== 1 || reliable[b] !== 1) continue;
      const guess = CANONICAL_EDGE_LENGTHS[e] * scale;
      this.estimates.add(e, distance(positions, a, b), guess * (1 - UNLEARNED_TOLERANCE), guess * (1 + UNLEARNED_TOLERANCE));
    }
  }
}

/**
 * Writes outScore [E]: how far each edge's length is outside its allowed band, as a multiple of
 * the tolerance (0 inside the band, ≥ 1 = fails); 0 where a joint is not a candidate.
 *
 * @param positions [15×3] canonical metres; candidate [15]
 * @param scale the person's size (BodyProportions.scale), for edges not yet learned
 * @param depth the person's distance from the sensor, metres
 */
export function boneLengthCue(
  positions: Float32Array,
  candidate: Uint8Array,
  lengths: EdgeLengths,
  scale: number,
  depth: number,
  relativeTolerance: number,
  noiseSigmas: number,
  outScore: Float32Array,
): void {
  const noise = noiseSigmas * jointNoiseSigma(depth);
  const learned = lengths.estimates;
  for (let e = 0; e < EDGE_COUNT; e++) {
    outScore[e] = 0;
    const a = EDGE_JOINTS[e * 2];
    const b = EDGE_JOINTS[e * 2 + 1];
    if (candidate[a] !== 1 || candidate[b] !== 1) continue;
    const ready = learned.ready[e] === 1;
    const expected = ready ? learned.values[e] : CANONICAL_EDGE_LENGTHS[e] * scale;
    const extra = ready ? 0 : UNLEARNED_TOLERANCE;
    const tolerance = (relativeTolerance + extra) * expected + noise;
    const length = distance(positions, a, b);
    const low = expected * (1 - EDGE_BAND[e * 2]);
    const high = expected * (1 + EDGE_BAND[e * 2 + 1]);
    const outside = length < low ? low - length : length > high ? length - high : 0;
    outScore[e] = outside / tolerance;
  }
}
