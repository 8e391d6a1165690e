import { REST_SENSOR_JOINTS } from '../../skeleton/restPose';
import { SENSOR_INDEX, type SensorJointName } from '../../skeleton/sensorJoints';
import { jointNoiseSigma } from './depthNoise';
import { RobustRunningMean } from './robustRunningMean';
import { medianInPlace } from '../../math/statistics';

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
export const CANONICAL_EDGE_LENGTHS: Float32Array = Float32Array.from({ length: EDGE_COUNT }, (_, e) => distance(REST_SENSOR_JOINTS, EDGE_JOINTS[e * 2], EDGE_JOINTS[e * 2 + 1]));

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

/**
 * Self-calibration: in the person's first seconds each edge's length is measured
 * from every frame in which both of its joints are tracked and steady (not jumping, not swapped),
 * whatever the other cues say: a tracker that places its joints its own way (Kinect v1's neck at
 * the shoulder centre, docs/sensor-profiles.md) has its own lengths, and an edge that failed
 * against the database's lengths could otherwise never be learned. The median of
 * CALIBRATION_SAMPLES samples, each within [CALIBRATION_MIN_RATIO, CALIBRATION_MAX_RATIO] of the
 * canonical length × the person's scale, becomes the length (a failure in fewer than half of the
 * samples cannot move a median). The band around it stays the database's (widening it by the
 * calibration's own spread was tried and lost jumps: docs/reliability.md). An edge that then fails
 * for RECALIBRATE_AFTER frames in a row while its joints are tracked and steady is measured again.
 */
export const CALIBRATION_SAMPLES = 45;
/** Samples after which the calibration's running median stands in for the length. */
export const CALIBRATION_MIN_SAMPLES = 9;
export const CALIBRATION_MIN_RATIO = 0.5;
export const CALIBRATION_MAX_RATIO = 2;
/** Frames (5 s at 30 fps) of continuous failure of a tracked, steady edge before it is measured again. */
export const RECALIBRATE_AFTER = 150;

/** Learned edge lengths (metres), one RobustRunningMean slot per edge, started by a self-calibration. */
export class EdgeLengths {
  readonly estimates = new RobustRunningMean(EDGE_COUNT, { warmUpSamples: EDGE_WARM_UP_SAMPLES, rate: EDGE_LEARNING_RATE, outlierFraction: EDGE_OUTLIER_FRACTION, restartAfter: EDGE_RESTART_AFTER });
  /** [E] samples collected by the calibration so far (CALIBRATION_SAMPLES once done). */
  readonly calibrationCount = new Int32Array(EDGE_COUNT);
  /** [E] running median of the calibration samples, metres (valid from CALIBRATION_MIN_SAMPLES on). */
  private readonly calibrationMedian = new Float64Array(EDGE_COUNT);
  private readonly samples = new Float64Array(EDGE_COUNT * CALIBRATION_SAMPLES);
  private readonly sorted = new Float64Array(CALIBRATION_SAMPLES);
  private readonly failingRun = new Int32Array(EDGE_COUNT);

  reset(): void {
    this.estimates.reset();
    this.calibrationCount.fill(0);
    this.calibrationMedian.fill(0);
    this.failingRun.fill(0);
  }

  /** True once edge e's calibration has finished. */
  calibrated(e: number): boolean {
    return this.calibrationCount[e] >= CALIBRATION_SAMPLES;
  }

  /** The learned length of edge e; while calibrating, the running median; else the canonical guess for a person of size `scale`. */
  current(e: number, scale: number): number {
    if (this.estimates.ready[e] === 1) return this.estimates.values[e];
    if (this.calibrationCount[e] >= CALIBRATION_MIN_SAMPLES) return this.calibrationMedian[e];
    return CANONICAL_EDGE_LENGTHS[e] * scale;
  }

  /** True while edge e's expected length is still the canonical guess (no calibration median yet). */
  guessing(e: number): boolean {
    return this.estimates.ready[e] !== 1 && this.calibrationCount[e] < CALIBRATION_MIN_SAMPLES;
  }
  /** True while edge e's length is not yet this person's (canonical guess or a short calibration): its tolerance is wider. */
  unlearned(e: number): boolean {
    return this.estimates.ready[e] !== 1 && !this.calibrated(e);
  }

  /**
   * Calibration step, before the cues: adds each edge whose two joints are `steady` (tracked,
   * not jumping or swapped) to its calibration while it lasts; `failing` [E] is the length
   * score of the previous frame (≥ 1 = failed), which restarts an edge that keeps failing.
   */
  calibrate(positions: Float32Array, steady: Uint8Array, scale: number, failing: Float32Array): void {
    for (let e = 0; e < EDGE_COUNT; e++) {
      const a = EDGE_JOINTS[e * 2];
      const b = EDGE_JOINTS[e * 2 + 1];
      if (steady[a] !== 1 || steady[b] !== 1) {
        this.failingRun[e] = 0;
        continue;
      }
      if (this.calibrated(e)) {
        this.failingRun[e] = failing[e] >= 1 ? this.failingRun[e] + 1 : 0;
        if (this.failingRun[e] < RECALIBRATE_AFTER) continue;
        // Persistently failing while tracked: the calibration, not the body, is wrong.
        this.calibrationCount[e] = 0;
        this.failingRun[e] = 0;
        this.estimates.forget(e);
      }
      const length = distance(positions, a, b);
      const guess = CANONICAL_EDGE_LENGTHS[e] * scale;
      if (!(length >= guess * CALIBRATION_MIN_RATIO && length <= guess * CALIBRATION_MAX_RATIO)) continue;
      const count = this.calibrationCount[e];
      this.samples[e * CALIBRATION_SAMPLES + count] = length;
      this.calibrationCount[e] = count + 1;
      if (count + 1 >= CALIBRATION_MIN_SAMPLES) this.calibrationMedian[e] = this.median(e, count + 1);
      // The calibration's median seeds the running estimate, which learns on from reliable frames.
      if (count + 1 === CALIBRATION_SAMPLES) this.estimates.seed(e, this.calibrationMedian[e]);
    }
  }

  /** Learns from the edges whose two joints are both reliable. */
  learn(positions: Float32Array, reliable: Uint8Array, scale: number): void {
    for (let e = 0; e < EDGE_COUNT; e++) {
      const a = EDGE_JOINTS[e * 2];
      const b = EDGE_JOINTS[e * 2 + 1];
      if (reliable[a] !== 1 || reliable[b] !== 1) continue;
      const guess = this.calibrated(e) ? this.calibrationMedian[e] : CANONICAL_EDGE_LENGTHS[e] * scale;
      const tolerance = this.calibrated(e) ? EDGE_OUTLIER_FRACTION : UNLEARNED_TOLERANCE;
      this.estimates.add(e, distance(positions, a, b), guess * (1 - tolerance), guess * (1 + tolerance));
    }
  }

  /** Median of the first `count` calibration samples of edge e (sorted in scratch; nothing allocated). */
  private median(e: number, count: number): number {
    const sorted = this.sorted;
    for (let i = 0; i < count; i++) sorted[i] = this.samples[e * CALIBRATION_SAMPLES + i];
    // Only the first `count` entries are sorted (the typed array's sort would take all of it).
    return medianInPlace(sorted, count);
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
  for (let e = 0; e < EDGE_COUNT; e++) {
    outScore[e] = 0;
    const a = EDGE_JOINTS[e * 2];
    const b = EDGE_JOINTS[e * 2 + 1];
    if (candidate[a] !== 1 || candidate[b] !== 1) continue;
    const expected = lengths.current(e, scale);
    // Before the calibration has its first median the expected length is the canonical guess,
    // and trackers differ from it by up to 1.7 × (Kinect v1's torso–neck): only lengths the
    // calibration itself would refuse fail then (docs/reliability.md, "(c) Bone lengths").
    const guessing = lengths.guessing(e);
    const extra = !guessing && lengths.unlearned(e) ? UNLEARNED_TOLERANCE : 0;
    const tolerance = (relativeTolerance + extra) * expected + noise;
    const length = distance(positions, a, b);
    const low = guessing ? expected * CALIBRATION_MIN_RATIO : expected * (1 - EDGE_BAND[e * 2]);
    const high = guessing ? expected * CALIBRATION_MAX_RATIO : expected * (1 + EDGE_BAND[e * 2 + 1]);
    const outside = length < low ? low - length : length > high ? length - high : 0;
    outScore[e] = outside / tolerance;
  }
}
