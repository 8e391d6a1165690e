import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';
import { REST_SENSOR_JOINTS, restSensorDistance } from '../skeleton/restPose';
import { RobustRunningMean } from './reliability/robustRunningMean';
import { medianInPlace } from '../math/statistics';

/** Kinds of measurement, by index into the state arrays. */
const MEASUREMENTS = [
  // name, joint pairs (left and right pooled), bones the ratio scales
  { name: 'upperArm', pairs: [['leftShoulder', 'leftElbow'], ['rightShoulder', 'rightElbow']], bones: ['leftLowerArm', 'rightLowerArm'] },
  { name: 'forearm', pairs: [['leftElbow', 'leftHand'], ['rightElbow', 'rightHand']], bones: ['leftHand', 'rightHand'] },
  { name: 'thigh', pairs: [['leftHip', 'leftKnee'], ['rightHip', 'rightKnee']], bones: ['leftLowerLeg', 'rightLowerLeg'] },
  { name: 'shin', pairs: [['leftKnee', 'leftFoot'], ['rightKnee', 'rightFoot']], bones: ['leftFoot', 'rightFoot'] },
  { name: 'hipWidth', pairs: [['leftHip', 'rightHip']], bones: ['leftUpperLeg', 'rightUpperLeg'] },
  { name: 'shoulderWidth', pairs: [['leftShoulder', 'rightShoulder']], bones: ['leftShoulder', 'rightShoulder', 'leftUpperArm', 'rightUpperArm'] },
  // The whole trunk, hips to neck: trackers put the torso joint at different heights, so it does not split the chain.
  { name: 'trunk', pairs: [['neck', 'midHip']], bones: ['spine', 'chest', 'upperChest', 'neck'] },
  { name: 'neckHead', pairs: [['neck', 'head']], bones: ['head'] },
] as const;

/** Number of kinds of measurement. */
export const MEASUREMENT_COUNT = MEASUREMENTS.length;
/** Names of the measurements, in state order (for the overlay and tests). */
export const MEASUREMENT_NAMES: readonly string[] = MEASUREMENTS.map((m) => m.name);

/**
 * Ratios accepted during the warm-up. Only reliable joints are measured, and trackers place
 * their joints their own way: Kinect v1's torso→neck is 1.72 × the canonical skeleton's
 * (docs/sensor-profiles.md), so a band of 0.6–1.6 left its upper trunk at the canonical length and
 * its neck 9 cm from where it was sensed. Half or twice the canonical length is a tracking error.
 */
export const MIN_RATIO = 0.5;
export const MAX_RATIO = 2;
/** Samples averaged before the estimate exists. */
export const WARM_UP_SAMPLES = 15;
/** EMA weight of one new sample once warmed up (time constant ≈ 1/rate frames). */
export const EMA_RATE = 0.01;
/** After the warm-up, a ratio further than this fraction from the estimate is ignored. */
export const OUTLIER_FRACTION = 0.12;
/** Consecutive rejected samples after which the warm-up restarts. */
export const RESTART_AFTER = 90;

/** Pseudo joint index for the midpoint of the two hips. */
const MID_HIP = -1;

/** Distance (m) between sensor joints a and b (MID_HIP = the hips' midpoint) on the rest pose. */
function restDistance(a: number, b: number): number {
  if (b !== MID_HIP) return restSensorDistance(a, b);
  const j = REST_SENSOR_JOINTS;
  const l = SENSOR_INDEX.leftHip * 3;
  const r = SENSOR_INDEX.rightHip * 3;
  return Math.hypot(j[a * 3] - (j[l] + j[r]) / 2, j[a * 3 + 1] - (j[l + 1] + j[r + 1]) / 2, j[a * 3 + 2] - (j[l + 2] + j[r + 2]) / 2);
}

const BI = BONE_INDEX;
/** Flattened joint pairs: [measurement][pair][2], −2 = unused slot. */
const PAIR_JOINTS = new Int8Array(MEASUREMENT_COUNT * 4).fill(-2);
/** Per bone: the measurement that scales it, or −1 (scaled by `scale`). */
const BONE_MEASUREMENT = new Int8Array(BONE_COUNT).fill(-1);
MEASUREMENTS.forEach((measurement, m) => {
  measurement.pairs.forEach((pair, p) => {
    for (let k = 0; k < 2; k++) {
      const name = pair[k];
      PAIR_JOINTS[m * 4 + p * 2 + k] = name === 'midHip' ? MID_HIP : SENSOR_INDEX[name];
    }
  });
  for (const bone of measurement.bones) BONE_MEASUREMENT[BI[bone]] = m;
});
/**
 * [M] 1 for the measurements between the limb joints (shoulders, elbows, hips, knees, feet);
 * 0 for those that end at a tracker's hand, neck, head or torso, which every tracker puts
 * somewhere else (docs/sensor-profiles.md: MediaPipe's hand is the wrist, forearm 0.83–0.88 ×
 * the canonical length; Azure's neck sits 5 cm up the neck, neck–head 0.64–0.71 ×). `scale` is
 * the median of these when any is measured, of all otherwise. In privacy mode the median of all
 * four measurements sensed there made the webcam's person 8 % smaller than NiTE2's (0.898
 * against 0.975 on held-out clip 14_25, seed 2071), so its synthesized legs were short and its
 * lower body 10 cm too high; with the upper arms and shoulders alone every profile gives 0.975.
 */
const SITE_FREE = Uint8Array.from(MEASUREMENTS, (m) => (m.name === 'upperArm' || m.name === 'shoulderWidth' || m.name === 'thigh' || m.name === 'shin' || m.name === 'hipWidth' ? 1 : 0));
/** Canonical length (m) of each measurement: its first joint pair on the rest pose, sensor sites included. */
const CANONICAL_LENGTH = Float64Array.from({ length: MEASUREMENT_COUNT }, (_, m) => restDistance(PAIR_JOINTS[m * 4], PAIR_JOINTS[m * 4 + 1]));

/**
 * Online estimate of the tracked person's bone lengths from the reliable sensor joints.
 *
 * Each measurement is a distance between two sensor joints divided by the same distance on
 * the rest pose of the canonical skeleton (REST_SENSOR_JOINTS), i.e. a
 * ratio near 1 for a person of canonical size. Left and right limbs are pooled into one
 * measurement. Per measurement (RobustRunningMean):
 *   - warm-up: plain mean of the first WARM_UP_SAMPLES plausible ratios (inside
 *     [MIN_RATIO, MAX_RATIO]);
 *   - then a slow exponential moving average (EMA_RATE per frame, ≈ 3 s time constant at
 *     30 fps) that ignores ratios more than OUTLIER_FRACTION away from the estimate;
 *   - after RESTART_AFTER consecutive rejections the estimate was wrong (e.g. a warm-up on a
 *     bad pose): the warm-up starts again.
 * `scale` is the median of the measured ratios; bones nobody measures (toes; the legs and the
 * pelvis in privacy mode, where hips, knees and feet are never sent) are scaled by it.
 * No allocation per update: all state is in preallocated typed arrays.
 */
export class BodyProportions {
  /** [B×3] REST_OFFSETS scaled to the person, metres. */
  readonly offsets: Float32Array = new Float32Array(BONE_COUNT * 3);
  /** Overall size relative to the canonical skeleton (1 = canonical): the median measured ratio. */
  scale = 1;
  /** Frames that contributed at least one measurement. */
  samples = 0;
  private readonly estimates = new RobustRunningMean(MEASUREMENT_COUNT, {
    warmUpSamples: WARM_UP_SAMPLES,
    rate: EMA_RATE,
    outlierFraction: OUTLIER_FRACTION,
    restartAfter: RESTART_AFTER,
  });
  private readonly sortScratch = new Float64Array(MEASUREMENT_COUNT);

  /** [M] current ratio per measurement (valid where `measured` is 1). */
  get ratios(): Float64Array {
    return this.estimates.values;
  }

  /** [M] 1 once a measurement has finished its warm-up. */
  get measured(): Uint8Array {
    return this.estimates.ready;
  }

  constructor() {
    this.reset();
  }

  /** Forgets the person: canonical offsets, scale 1. */
  reset(): void {
    this.offsets.set(REST_OFFSETS);
    this.scale = 1;
    this.samples = 0;
    this.estimates.reset();
  }

  /**
   * Adds one frame. `jointPositions` [15×3] canonical metres; `reliable` [15] 1 where the joint
   * can be trusted. Only distances between two reliable joints count.
   */
  update(jointPositions: Float32Array, reliable: Uint8Array): void {
    let contributed = false;
    let changed = false;
    for (let m = 0; m < MEASUREMENT_COUNT; m++) {
      let sum = 0;
      let count = 0;
      for (let p = 0; p < 2; p++) {
        const a = PAIR_JOINTS[m * 4 + p * 2];
        const b = PAIR_JOINTS[m * 4 + p * 2 + 1];
        if (a === -2) continue;
        const length = pairDistance(jointPositions, reliable, a, b);
        if (length > 0) {
          sum += length;
          count++;
        }
      }
      if (count === 0) continue;
      if (this.estimates.add(m, sum / count / CANONICAL_LENGTH[m], MIN_RATIO, MAX_RATIO)) changed = true;
      contributed = true;
    }
    if (contributed) this.samples++;
    if (changed) this.recompute();
  }

  /** Median ratio → scale; then every bone's offset from its measurement or the scale. */
  private recompute(): void {
    let n = 0;
    for (let m = 0; m < MEASUREMENT_COUNT; m++) if (this.measured[m] === 1 && SITE_FREE[m] === 1) this.sortScratch[n++] = this.ratios[m];
    if (n === 0) for (let m = 0; m < MEASUREMENT_COUNT; m++) if (this.measured[m] === 1) this.sortScratch[n++] = this.ratios[m];
    // The first n entries of the scratch are sorted in place (no subarray view: nothing is allocated).
    if (n > 0) this.scale = medianInPlace(this.sortScratch, n);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const m = BONE_MEASUREMENT[bone];
      const factor = m >= 0 && this.measured[m] === 1 ? this.ratios[m] : this.scale;
      for (let axis = 0; axis < 3; axis++) this.offsets[bone * 3 + axis] = REST_OFFSETS[bone * 3 + axis] * factor;
    }
  }
}

/** Distance (m) between two reliable joints (MID_HIP = the hips' midpoint), or 0 when unusable. */
function pairDistance(positions: Float32Array, reliable: Uint8Array, a: number, b: number): number {
  let bx: number, by: number, bz: number;
  if (b === MID_HIP) {
    const l = SENSOR_INDEX.leftHip;
    const r = SENSOR_INDEX.rightHip;
    if (reliable[l] !== 1 || reliable[r] !== 1) return 0;
    bx = (positions[l * 3] + positions[r * 3]) / 2;
    by = (positions[l * 3 + 1] + positions[r * 3 + 1]) / 2;
    bz = (positions[l * 3 + 2] + positions[r * 3 + 2]) / 2;
  } else {
    if (reliable[b] !== 1) return 0;
    bx = positions[b * 3];
    by = positions[b * 3 + 1];
    bz = positions[b * 3 + 2];
  }
  if (reliable[a] !== 1) return 0;
  const d = Math.hypot(positions[a * 3] - bx, positions[a * 3 + 1] - by, positions[a * 3 + 2] - bz);
  return Number.isFinite(d) ? d : 0;
}
