import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { DatabaseFrames } from './databaseFrames';
import { decayOffset } from './inertialization';
import type { FillerProportions } from './poseFiller';
import type { CanonicalObservation } from './toCanonical';

/** How fast the floor estimate from the head and shoulders may sink, m/s (it rises at once). */
export const FLOOR_DECAY = 0.02;
/**
 * Weight of one frame in the floor estimate from the sensed feet (an EMA, ≈ 50 frames = 1.7 s
 * at 30 fps): a floor seen lower than the estimate is taken at once, a higher one slowly, so
 * one lifted foot does not raise the floor.
 */
export const FLOOR_FROM_FEET_RATE = 0.02;
/** Height of the sensed foot joint (the ankle) above the floor for a person of canonical size, metres. */
export const ANKLE_HEIGHT = 0.08;
/** Lowest hips height of a standing avatar, as a fraction of the standing hips height. */
export const STANDING_FRACTION = 0.95;
/** Weight of one frame in the running mean of the sensed neck's height over the shoulders (≈ 3 s at 30 fps). */
const NECK_SITE_RATE = 0.01;
/** Every how many database frames the neck's height over the shoulders is measured at load. */
const NECK_SITE_STRIDE = 8;
/** Root source keys: a change of key is a switch of source, inertialized. */
const NO_KEY = -1;
const SENSED_HIPS_KEY = -2;
const HUNG_FROM_NECK_KEY = -3;
const ORIGIN: readonly number[] = [0, 0, 0];

/** The root is hung under the sensed neck this frame: the hips are not reliable, the neck is. */
export function hangsFromNeck(observation: CanonicalObservation, reliable: Uint8Array): boolean {
  return !(observation.rootSensed && observation.boneSensed[BONE_INDEX.hips]) && reliable[SENSOR_INDEX.neck] === 1;
}

/**
 * Where the output's hips go, and the floor under them (canonical metres, y up):
 *  - the sensed hips when reliable; the floor is then under the sensed feet;
 *  - else hung under the sensed neck (x, z) at the height a standing person's neck gives, over
 *    a floor that is the highest such estimate seen lately, the hips never lower than
 *    STANDING_FRACTION of standing (privacy mode; a seated user's avatar stands);
 *  - else where they were, moved as the segment moves its root, at the segment's height over
 *    the floor.
 * A switch between these is inertialized: the position keeps its place and velocity and the
 * offset decays with the configured half-life. Allocates nothing per frame.
 */
export class RootAnchor {
  /**
   * [3] output hips position, canonical metres. place() writes it; the caller may move it after
   * (foot lock, limb reach), and the next place() measures the output's velocity from there.
   */
  readonly position = new Float32Array(3);

  private readonly frames: DatabaseFrames;
  /** The NiTE2 neck site's mean height over the shoulder sites in the database's motion, canonical metres. */
  private readonly databaseNeckAboveShoulders: number;
  private floorHeight = 0;
  private floorKnown = false;
  private neckAboveShoulders = 0;
  private neckSiteSamples = 0;
  /** place() calls since the last reset. */
  private placed = 0;
  private rootKey = NO_KEY;
  private readonly rootTarget = new Float32Array(3);
  private readonly previousRootTarget = new Float32Array(3);
  private readonly previousRoot = new Float32Array(3);
  private readonly rootOffset = new Float32Array(3);
  private readonly rootVelocity = new Float32Array(3);
  /** [0..2] the database root of the frame played, [3..5] of the one before, metres. */
  private readonly databaseRoot = new Float32Array(6);

  constructor(frames: DatabaseFrames) {
    this.frames = frames;
    this.databaseNeckAboveShoulders = meanNeckAboveShoulders(frames);
  }

  /** Estimated floor height (canonical y, metres). */
  get floorY(): number {
    return this.floorHeight;
  }

  /**
   * Forgets the person and the floor (a new user). The last target is kept: with nothing to
   * anchor to, the first root starts from it.
   */
  reset(): void {
    this.floorKnown = false;
    this.floorHeight = 0;
    this.neckAboveShoulders = 0;
    this.neckSiteSamples = 0;
    this.placed = 0;
    this.rootKey = NO_KEY;
    this.rootOffset.fill(0);
    this.rootVelocity.fill(0);
  }

  /**
   * Root position of this frame into `position`, inertialized. `frame` is the database frame
   * played; `previousFrame` the one played the step before when the segment plays on, else −1.
   * `neckAboveRoot[neckIndex…+2]`: the neck joint relative to the root with this frame's
   * hips…upperChest rotations and the person's proportions (metres; read only when hanging).
   * Half-life and dt in seconds.
   */
  place(
    observation: CanonicalObservation,
    reliable: Uint8Array,
    proportions: FillerProportions,
    frame: number,
    previousFrame: number,
    halfLife: number,
    dt: number,
    neckAboveRoot: ArrayLike<number>,
    neckIndex: number,
  ): void {
    const scale = proportions.scale;
    const root = this.rootTarget;
    this.frames.root(frame, this.databaseRoot, 0);
    const neck = SENSOR_INDEX.neck;
    let key: number;
    if (observation.rootSensed && observation.boneSensed[BONE_INDEX.hips]) {
      root.set(observation.rootPosition);
      key = SENSED_HIPS_KEY;
      this.observeFloorFromFeet(observation, reliable, proportions);
    } else if (reliable[neck]) {
      const np = neck * 3;
      root[0] = observation.jointPositions[np] - neckAboveRoot[neckIndex];
      root[2] = observation.jointPositions[np + 2] - neckAboveRoot[neckIndex + 2];
      // The body hangs from the sensed neck; the floor is where a standing person's feet would
      // be: the highest such estimate seen lately (sitting lowers the neck, never raises it).
      const standingRoot = REST_ROOT_POSITION[1] * scale;
      const hung = observation.jointPositions[np + 1] - this.neckSiteHeight(observation, reliable, scale) - neckAboveRoot[neckIndex + 1];
      const floorSeen = hung - standingRoot;
      if (!this.floorKnown) {
        this.floorHeight = floorSeen;
        this.floorKnown = true;
      } else {
        this.floorHeight = Math.max(floorSeen, this.floorHeight - FLOOR_DECAY * dt);
      }
      // A seated (or crouching) user's avatar stands: the hips stay near standing height.
      root[1] = Math.max(hung, this.floorHeight + standingRoot * STANDING_FRACTION);
      key = HUNG_FROM_NECK_KEY;
    } else {
      // Nothing to anchor to: keep the last root and let the segment move it.
      root.set(this.previousRootTarget);
      if (previousFrame >= 0) {
        this.frames.root(previousFrame, this.databaseRoot, 3);
        root[0] += (this.databaseRoot[0] - this.databaseRoot[3]) * scale;
        root[2] += (this.databaseRoot[2] - this.databaseRoot[5]) * scale;
      }
      root[1] = this.floorHeight + this.databaseRoot[1] * scale;
      key = this.rootKey;
    }
    const position = this.position;
    if (key !== this.rootKey && this.placed > 0) {
      for (let c = 0; c < 3; c++) {
        const velocity = this.placed > 1 ? (position[c] - this.previousRoot[c]) / dt : 0;
        // The new source has no velocity of its own yet: its last target belongs to the old
        // source, and their difference (the jump between the two) read as a velocity threw the
        // hips backwards for a frame and then past the target. The offset carries the output's velocity.
        this.rootOffset[c] = position[c] + velocity * dt - root[c];
        this.rootVelocity[c] = velocity;
      }
    } else if (this.placed > 0) {
      decayOffset(this.rootOffset, this.rootVelocity, 0, 3, halfLife, dt);
    }
    this.rootKey = key;
    this.previousRootTarget.set(root);
    this.previousRoot.set(position);
    for (let c = 0; c < 3; c++) position[c] = root[c] + this.rootOffset[c];
    this.placed++;
  }

  /**
   * How far the tracker's neck joint sits above the skeleton's neck joint, metres: the sensed
   * neck's height over the sensed shoulders (a running mean, NECK_SITE_RATE per frame) less what
   * the database's motion gives for NiTE2's neck site (meanNeckAboveShoulders). Trackers put their
   * neck anywhere from the shoulder line (MediaPipe) to halfway up the neck (Azure, 5 cm above
   * NiTE2's: docs/sensor-profiles.md), while they all put the shoulders at the shoulder joints.
   * Hung from Azure's neck, the held-out privacy lower body was 8 cm too high (docs/evaluation.md).
   */
  private neckSiteHeight(observation: CanonicalObservation, reliable: Uint8Array, scale: number): number {
    const left = SENSOR_INDEX.leftShoulder;
    const right = SENSOR_INDEX.rightShoulder;
    const p = observation.jointPositions;
    if (reliable[left] && reliable[right]) {
      const above = p[SENSOR_INDEX.neck * 3 + 1] - (p[left * 3 + 1] + p[right * 3 + 1]) / 2;
      if (this.neckSiteSamples === 0) this.neckAboveShoulders = above;
      else this.neckAboveShoulders += (above - this.neckAboveShoulders) * Math.max(NECK_SITE_RATE, 1 / (this.neckSiteSamples + 1));
      this.neckSiteSamples++;
    }
    return this.neckSiteSamples > 0 ? this.neckAboveShoulders - this.databaseNeckAboveShoulders * scale : 0;
  }

  /** With the legs sensed the floor is under the feet. */
  private observeFloorFromFeet(observation: CanonicalObservation, reliable: Uint8Array, proportions: FillerProportions): void {
    const left = SENSOR_INDEX.leftFoot;
    const right = SENSOR_INDEX.rightFoot;
    if (!reliable[left] && !reliable[right]) return;
    let lowest = Infinity;
    if (reliable[left]) lowest = Math.min(lowest, observation.jointPositions[left * 3 + 1]);
    if (reliable[right]) lowest = Math.min(lowest, observation.jointPositions[right * 3 + 1]);
    const seen = lowest - ANKLE_HEIGHT * proportions.scale;
    this.floorHeight = this.floorKnown ? Math.min(this.floorHeight + FLOOR_FROM_FEET_RATE * (seen - this.floorHeight), seen) : seen;
    this.floorKnown = true;
  }
}

/**
 * Mean height (canonical metres) of the NiTE2 neck site over the midpoint of the two shoulder
 * sites in the database's frames (every NECK_SITE_STRIDE-th, canonical proportions): the
 * mocap's clavicles lift the shoulders, so this is not the rest pose's 2 cm. Allocates (load time).
 */
function meanNeckAboveShoulders(frames: DatabaseFrames): number {
  const local = new Float32Array(BONE_COUNT * 4);
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const J = SENSOR_INDEX;
  let sum = 0;
  let count = 0;
  for (let f = 0; f < frames.database.frames; f += NECK_SITE_STRIDE) {
    frames.local(f, local);
    forwardKinematics(local, ORIGIN, REST_OFFSETS, positions, world);
    sensorJointPositions(positions, world, joints);
    sum += joints[J.neck * 3 + 1] - (joints[J.leftShoulder * 3 + 1] + joints[J.rightShoulder * 3 + 1]) / 2;
    count++;
  }
  return count > 0 ? sum / count : 0;
}
