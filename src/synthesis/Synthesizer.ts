import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, BONE_PARENT, REST_END_SITES } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { SENSABLE_BONE, SENSOR_SITE_OFFSETS } from '../skeleton/sensorMapping';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { headingOf, removeHeading } from '../math/heading';
import { copyQuaternionsFlat, multiplyInverseFirstFlat, multiplyQuaternionsFlat } from '../math/quaternionLog';
import { DEFAULT_SYNTHESIS_CONFIG, isValidConfigValue, MAX_DT, MAX_K, SYNTHESIS_CONFIG_RANGES, type SynthesisConfig } from './synthesisConfig';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from './boneSource';
import type { FillerProportions } from './poseFiller';
import type { CanonicalObservation } from './toCanonical';
import { DatabaseFrames } from './databaseFrames';
import { SegmentSearch } from './segmentSearch';
import { ConnectionSearch, type Connection } from './connectionSearch';
import { FEATURE_COUNT, NeckTrajectory, rankByTrajectory, restNeckHeight, segmentTrajectoryFeatures, TRAJECTORY_JOINT, type TrajectoryFeatures } from './neckTrajectory';
import { FILLED_LOW_PASS_BONE, FILLED_LOW_PASS_HZ, lowPassRotation } from './filledLowPass';
import { applyOffset, decayOffset, inertializeSwitch } from './inertialization';
import { HeadingFilter } from './headingFilter';
import { hangsFromNeck, RootAnchor } from './rootAnchor';
import { FootLock } from './footLock';
import { LimbReach } from './limbReach';
import { ARM_HOLD_BONES, ARM_HOLD_HALF_LIFE, holdWeight, ReliablePoseHold } from './reliablePoseHold';
import { AIM_CHILD, AIM_JOINT, aimBone } from './sensedDirections';

/**
 * Weight of the trajectory features against the rotation distance when the hips are not sensed
 * (neckTrajectory.ts), and how many candidates are drawn per one kept. Chosen on seed base 2000
 * from 0, 0.3, 1, 3 (privacy lower body, mean over the profiles: 136.8, 137.9, 136.0, 136.6 mm);
 * at 1000, 145.1 → 142.4 mm (docs/evaluation.md, "Privacy mode").
 */
export const TRAJECTORY_WEIGHT = 1;
export const TRAJECTORY_CANDIDATES = 3;
/** Output frames of history compared by the connection cost (d of equation 4). */
export const CONNECTION_HISTORY = 5;
const SENSOR_KEY = -2;
const ORIGIN: readonly number[] = [0, 0, 0];
const NO_KEY = -1;
/** Source keys of a bone whose direction is sensed and whose twist comes from segment s: DIRECTION_KEY − s. */
const DIRECTION_KEY = -3;
const segmentWorld = new Quaternion();
const sensedWorld = new Quaternion();
const parentWorld = new Quaternion();
const segmentDirection = new Vector3();
const sensedDirection = new Vector3();
const directionSwing = new Quaternion();

/**
 * Segment synthesis (method.md §2.4): per frame, the output pose r(t) takes every reliable
 * sensed bone from the sensor and every other bone from a stored motion segment.
 *  - A new segment is chosen when the set of reliable bones changes or when the previous frame
 *    used the last frame of the current segment: k-NN over segment means (SegmentSearch), then
 *    the frame that connects best with the last d output frames (ConnectionSearch, eq. 4).
 *  - Otherwise the current segment plays forward, one stored frame per output frame.
 *  - Every switch of a bone's source (segment → segment, sensor ↔ segment) is inertialized: the
 *    output keeps its position and velocity and the offset decays with the configured half-life.
 *  - A filled arm bone is pulled from the segment's rotation towards its last reliable one, the
 *    pull halving every ARM_HOLD_HALF_LIFE (reliablePoseHold.ts).
 *  - Root: the sensed hips when reliable; otherwise the body is hung under the sensed neck
 *    (x, z) with its height from the segment over an estimated floor (privacy mode, and a seated
 *    user's avatar stands: rootAnchor.ts); planted feet of the segment are locked with two-bone IK.
 *  - The segment's hips turn to the sensed heading, low-passed when it comes from the shoulders
 *    alone (headingFilter.ts).
 * All state is preallocated; step() allocates nothing.
 */
export class Synthesizer {
  /** [B×4] output local rotations (x,y,z,w). */
  readonly rotations = new Float32Array(BONE_COUNT * 4);
  /** [3] output hips position, canonical metres (the root anchor's, moved by the foot lock and limb reach). */
  readonly rootPosition: Float32Array;
  /** [B] SOURCE_SENSOR / SOURCE_REPLACED / SOURCE_NEVER_SENSED. */
  readonly boneSource = new Uint8Array(BONE_COUNT);
  /** [B×3] output joint positions from the last step (with the person's proportions). */
  readonly positions = new Float32Array(BONE_COUNT * 3);
  /** The segment filling the unsensed bones (−1 before the first frame). */
  segment = -1;
  /** The database frame played this step. */
  frame = -1;
  /** Segment selections made so far (for tests and stats). */
  selections = 0;

  private config: SynthesisConfig;
  private readonly frames: DatabaseFrames;
  private readonly search: SegmentSearch;
  private readonly connection: ConnectionSearch;
  private readonly footLock = new FootLock();
  private readonly limbReach = new LimbReach(BONE_COUNT);
  private readonly reliablePose = new ReliablePoseHold();
  private readonly rootAnchor: RootAnchor;
  private readonly headingFilter: HeadingFilter;
  private readonly fps: number;
  private segmentStop = 0;
  private lastFrame = -1;
  private lastMask = -1;
  private steps = 0;

  private readonly candidates = new Int32Array(MAX_K);
  private readonly distances = new Float64Array(MAX_K);
  private readonly result: Connection = { segment: -1, frame: -1, cost: 0 };
  private readonly query = new Float32Array(BONE_COUNT * 4);
  private readonly mask = new Uint8Array(BONE_COUNT);
  private readonly knnWeights = new Float32Array(BONE_COUNT).fill(1);
  private readonly connectionWeights = new Float32Array(BONE_COUNT).fill(1);
  private readonly history = new Float32Array(CONNECTION_HISTORY * BONE_COUNT * 4);
  private historyCount = 0;

  private readonly databaseLocal = new Float32Array(BONE_COUNT * 4);
  private readonly target = new Float32Array(BONE_COUNT * 4);
  /** [B×4] sensed world rotations aimed at their joints from the drawn skeleton (sensedDirections.ts). */
  private readonly aimed = new Float32Array(BONE_COUNT * 4);
  /** [B×3] the output's joints as drawn while the targets are computed, metres. */
  private readonly drawnJoints = new Float32Array(BONE_COUNT * 3);
  private readonly previousTarget = new Float32Array(BONE_COUNT * 4);
  private readonly previousOutput = new Float32Array(BONE_COUNT * 4);
  private readonly world = new Float32Array(BONE_COUNT * 4);
  private readonly sourceKey = new Int32Array(BONE_COUNT).fill(NO_KEY);
  private readonly offsets = new Float32Array(BONE_COUNT * 3);
  private readonly offsetVelocities = new Float32Array(BONE_COUNT * 3);
  /** Where the head bone must start for the head site to land on the sensed head, metres. */
  private readonly headTarget = new Float32Array(3);
  /**
   * The segments' trajectory features (neckTrajectory.ts), fetched at the first choice that uses
   * them: they cost 15–20 ms for the shipped database (0.3–0.5 s for a million frames), which the
   * load of a pipeline that never loses the hips should not pay.
   */
  private trajectory: TrajectoryFeatures | null = null;
  private readonly neckTrajectory = new NeckTrajectory();
  private readonly queryFeatures = new Float32Array(FEATURE_COUNT);
  private readonly costs = new Float64Array(MAX_K);
  private readonly standingNeckHeight = restNeckHeight();

  constructor(database: SegmentDatabase, config: Partial<SynthesisConfig> = {}) {
    this.frames = new DatabaseFrames(database);
    this.search = new SegmentSearch(database);
    this.connection = new ConnectionSearch(this.frames, CONNECTION_HISTORY);
    this.fps = database.fps;
    this.rootAnchor = new RootAnchor(this.frames);
    this.rootPosition = this.rootAnchor.position;
    this.headingFilter = new HeadingFilter(this.frames);
    this.config = { ...DEFAULT_SYNTHESIS_CONFIG };
    this.configure(config);
    this.reset();
  }

  /** Estimated floor height (canonical y, metres). */
  get floorY(): number {
    return this.rootAnchor.floorY;
  }

  /** Changes K, the half-life or privacy; takes effect on the next step. */
  configure(config: Partial<SynthesisConfig>): void {
    const next = { ...this.config, ...config };
    for (const key of ['k', 'halfLife'] as const) {
      if (!isValidConfigValue(key, next[key])) throw new RangeError(`${key} must be ${SYNTHESIS_CONFIG_RANGES[key]} (got ${next[key]})`);
    }
    this.config = next;
  }

  /** Forgets the person and the motion (a new user). */
  reset(): void {
    this.segment = -1;
    this.frame = -1;
    this.lastFrame = -1;
    this.lastMask = -1;
    this.steps = 0;
    this.historyCount = 0;
    this.rootAnchor.reset();
    this.headingFilter.reset();
    this.sourceKey.fill(NO_KEY);
    this.offsets.fill(0);
    this.offsetVelocities.fill(0);
    this.footLock.reset();
    this.neckTrajectory.reset();
    this.limbReach.reset();
    this.reliablePose.reset();
    for (let b = 0; b < BONE_COUNT; b++) {
      this.rotations.set([0, 0, 0, 1], b * 4);
      this.previousOutput.set([0, 0, 0, 1], b * 4);
    }
  }

  /**
   * One output frame. `observation` must come from toCanonical with only the reliable joints
   * used (so boneSensed marks the reliable sensed bones); `reliableJoints` [15] is that mask.
   * `selection` (the same joints, smoothed more) is the k-NN query when given; else `observation`.
   */
  step(observation: CanonicalObservation, reliableJoints: Uint8Array, proportions: FillerProportions, dt: number, selection: CanonicalObservation = observation): void {
    dt = dt > 0 && dt < MAX_DT ? dt : 1 / this.fps;
    const sensed = observation.boneSensed;
    let mask = 0;
    for (let b = 0; b < BONE_COUNT; b++) if (sensed[b]) mask |= 1 << b;
    if (reliableJoints[TRAJECTORY_JOINT] === 1) {
      const heading = selection.headingSensed ? selection.heading : this.headingFilter.outputHeading;
      this.neckTrajectory.push(selection.jointPositions, TRAJECTORY_JOINT * 3, heading, this.rootAnchor.floorY, proportions.scale, this.standingNeckHeight, dt);
    } else this.neckTrajectory.interrupt();
    if (this.segment < 0 || this.frame >= this.segmentStop || mask !== this.lastMask) this.select(selection);
    this.lastMask = mask;

    this.frames.local(this.frame, this.databaseLocal);
    const continuous = this.frame === this.lastFrame + 1;
    this.targetsAndOutput(observation, reliableJoints, proportions, continuous, dt);
    this.place(proportions);
    this.applyFootLock(observation, proportions, dt);
    // A limb whose middle joint is unreliable still reaches its reliable end (limbReach.ts).
    this.limbReach.apply(reliableJoints, observation.jointPositions, this.rotations, this.rootPosition, proportions.offsets, proportions.scale, dt, this.positions);
    this.pushHistory();

    for (let b = 0; b < BONE_COUNT; b++) this.boneSource[b] = sensed[b] ? SOURCE_SENSOR : SENSABLE_BONE[b] ? SOURCE_REPLACED : SOURCE_NEVER_SENSED;
    this.lastFrame = this.frame;
    this.frame++;
    this.steps++;
  }

  /** Chooses the segment and frame to play (k-NN, then equation 4). */
  private select(observation: CanonicalObservation): void {
    const sensed = observation.boneSensed;
    const heading = observation.headingSensed ? observation.heading : this.headingFilter.outputHeading;
    let bones = 0;
    for (let b = 0; b < BONE_COUNT; b++) {
      this.mask[b] = sensed[b];
      if (sensed[b]) {
        removeHeading(observation.worldRotations, b * 4, heading, this.query, b * 4);
        bones++;
      }
    }
    if (bones === 0) {
      // Nothing reliable: look for segments like the pose we show now.
      if (this.historyCount > 0) {
        copyQuaternionsFlat(this.history, 0, this.query, 0, BONE_COUNT);
        this.mask.fill(1);
      } else {
        this.query.fill(0);
        for (let b = 0; b < BONE_COUNT; b++) this.query[b * 4 + 3] = 1;
        this.mask.fill(1);
      }
    }
    // Without sensed hips (privacy mode) the rotations say little about the legs: more candidates
    // are drawn and ranked by what the neck does over time as well (neckTrajectory.ts).
    const useTrajectory = !sensed[BONE_INDEX.hips] && this.neckTrajectory.features(this.queryFeatures);
    const k = useTrajectory ? Math.min(MAX_K, this.config.k * TRAJECTORY_CANDIDATES) : this.config.k;
    let found = this.search.nearest(this.query, this.mask, this.knnWeights, k, this.candidates, this.distances);
    if (useTrajectory) {
      this.trajectory ??= segmentTrajectoryFeatures(this.frames);
      found = rankByTrajectory(this.candidates, this.distances, this.costs, found, this.config.k, this.trajectory.features, this.trajectory.spread, this.queryFeatures, TRAJECTORY_WEIGHT);
    }
    this.connection.best(this.candidates, found, this.history, this.historyCount, this.connectionWeights, this.result);
    const segment = this.result.segment >= 0 ? this.result.segment : this.candidates[0] ?? 0;
    const ranges = this.frames.database.segmentRanges;
    this.segment = segment;
    this.segmentStop = ranges[segment * 3 + 1];
    this.frame = this.result.frame >= 0 ? this.result.frame : ranges[segment * 3];
    this.selections++;
  }

  /** Per-bone targets (sensor or segment), inertialized at switches, into rotations/world. */
  private targetsAndOutput(observation: CanonicalObservation, reliableJoints: Uint8Array, proportions: FillerProportions, continuous: boolean, dt: number): void {
    const sensed = observation.boneSensed;
    const halfLife = this.config.halfLife;
    const hips = BONE_INDEX.hips;
    const neckBone = BONE_INDEX.neck;
    const previousFrame = continuous ? this.lastFrame : -1;
    // The segment's hips turn to the user's heading (or keep turning as the segment does).
    const databaseHeading = headingOf(this.databaseLocal, hips * 4);
    const wantedHeading = this.headingFilter.wanted(observation, databaseHeading, previousFrame, dt);
    removeHeading(this.databaseLocal, hips * 4, databaseHeading - wantedHeading, this.databaseLocal, hips * 4);

    // The output's joints as drawn so far (parents first): where each bone starts. A body hung
    // from the sensed neck (privacy mode) has its root only once hips…upperChest are known, so
    // until the neck it is drawn from the origin, aims nothing, and is moved under the neck then.
    const hanging = hangsFromNeck(observation, reliableJoints);
    if (!hanging) this.rootAnchor.place(observation, reliableJoints, proportions, this.frame, previousFrame, halfLife, dt, ORIGIN, 0);
    let aiming = !hanging;
    for (let c = 0; c < 3; c++) this.drawnJoints[c] = hanging ? 0 : this.rootPosition[c];
    for (let b = 0; b < BONE_COUNT; b++) {
      const parent = BONE_PARENT[b];
      const o = b * 4;
      if (parent >= 0) drawnJoint(this.world, parent, proportions.offsets, b, this.drawnJoints);
      if (b === neckBone && hanging) {
        this.rootAnchor.place(observation, reliableJoints, proportions, this.frame, previousFrame, halfLife, dt, this.drawnJoints, neckBone * 3);
        // Bones 0…neck are exactly the neck's chain (hips, spine, chest, upperChest: parents first).
        for (let j = 0; j <= neckBone; j++) for (let c = 0; c < 3; c++) this.drawnJoints[j * 3 + c] += this.rootPosition[c];
        aiming = true;
      }
      const directionOnly = sensed[b] === 1 && observation.boneDirectionOnly[b] === 1 && parent >= 0;
      const key = !sensed[b] ? this.segment : directionOnly ? DIRECTION_KEY - this.segment : SENSOR_KEY;
      if (directionOnly) this.directionTarget(observation, b);
      else if (sensed[b]) {
        const aim = AIM_JOINT[b];
        if (b === neckBone && aiming && reliableJoints[SENSOR_INDEX.head] === 1 && sensed[BONE_INDEX.head] === 1) {
          // The neck points at where the head bone must start for its head site to land on the
          // sensed head: the sensed head less the site turned by the head's sensed rotation.
          headSiteTarget(observation, proportions.scale, this.headTarget);
          copyQuaternionsFlat(observation.worldRotations, o, this.aimed, o, 1);
          aimBone(this.aimed, b, proportions.offsets, BONE_INDEX.head * 3, this.drawnJoints, b * 3, this.headTarget, 0);
          multiplyInverseFirstFlat(this.world, parent * 4, this.aimed, o, this.target, o);
        } else if (aim >= 0 && aiming && reliableJoints[aim] === 1 && parent >= 0) {
          // Aim from where the output draws the bone at the sensed joint (sensedDirections.ts).
          copyQuaternionsFlat(observation.worldRotations, o, this.aimed, o, 1);
          aimBone(this.aimed, b, proportions.offsets, AIM_CHILD[b] * 3, this.drawnJoints, b * 3, observation.jointPositions, aim * 3);
          multiplyInverseFirstFlat(this.world, parent * 4, this.aimed, o, this.target, o);
        } else if (parent < 0) copyQuaternionsFlat(observation.worldRotations, o, this.target, o, 1);
        else multiplyInverseFirstFlat(this.world, parent * 4, observation.worldRotations, o, this.target, o);
      } else {
        copyQuaternionsFlat(this.databaseLocal, o, this.target, o, 1);
        if (ARM_HOLD_BONES[b]) {
          this.reliablePose.advance(b, dt);
          this.reliablePose.pull(b, this.target, o, holdWeight(this.reliablePose.age[b], ARM_HOLD_HALF_LIFE));
        }
      }
      const switched = key !== this.sourceKey[b] || (key !== SENSOR_KEY && !continuous);
      if (switched && this.steps > 0) {
        // Velocity of the new source over the last frame, when it has one.
        let hasTargetVelocity = false;
        if (key === SENSOR_KEY && this.sourceKey[b] === SENSOR_KEY) hasTargetVelocity = true;
        const segmentHasPrevious = key >= 0 && this.frame - 1 >= this.clipStartOf(this.frame);
        if (segmentHasPrevious) {
          this.frames.boneLocal(this.frame - 1, b, this.previousTarget, o);
          if (b === hips) removeHeading(this.previousTarget, o, databaseHeading - wantedHeading, this.previousTarget, o);
          hasTargetVelocity = true;
        }
        if (key >= 0 && ARM_HOLD_BONES[b]) {
          // The pull towards the last reliable pose moves the target as its weight fades: the
          // previous target is made as this one was a frame ago (from this frame of the segment
          // when it has none before), so that motion counts as the target's velocity.
          if (!segmentHasPrevious) copyQuaternionsFlat(this.databaseLocal, o, this.previousTarget, o, 1);
          this.reliablePose.pull(b, this.previousTarget, o, holdWeight(this.reliablePose.age[b] - dt, ARM_HOLD_HALF_LIFE));
          hasTargetVelocity = true;
        }
        // The output keeps where it was going and its angular velocity (one output frame: none).
        inertializeSwitch(this.rotations, this.steps > 1 ? this.previousOutput : null, this.target, hasTargetVelocity ? this.previousTarget : null, b, dt, this.offsets, this.offsetVelocities);
      } else if (this.steps > 0) {
        decayOffset(this.offsets, this.offsetVelocities, b * 3, 3, halfLife, dt);
      }
      this.sourceKey[b] = key;
      copyQuaternionsFlat(this.target, o, this.previousTarget, o, 1);
      copyQuaternionsFlat(this.rotations, o, this.previousOutput, o, 1);
      // Output = exp(offset) · target.
      applyOffset(this.offsets, this.target, b, this.rotations);
      // Filled trunk and legs move no faster than a person who stands (filledLowPass.ts).
      if (!sensed[b] && FILLED_LOW_PASS_BONE[b] === 1 && this.steps > 0) lowPassRotation(this.previousOutput, this.rotations, b, FILLED_LOW_PASS_HZ, dt);
      if (sensed[b] && ARM_HOLD_BONES[b]) this.reliablePose.remember(b, this.rotations, o);
      if (parent < 0) copyQuaternionsFlat(this.rotations, o, this.world, o, 1);
      else multiplyQuaternionsFlat(this.world, parent * 4, this.rotations, o, this.world, o);
    }
    this.headingFilter.follow(observation, headingOf(this.world, hips * 4));
  }

  /**
   * Target of a bone whose direction is sensed but not its twist (observation.boneDirectionOnly):
   * the segment's rotation of the bone under the output's parent, swung by the shortest arc onto
   * the sensed direction. Keeps the segment's twist, so the bones below it (filled from the
   * segment) do not spin about the limb when its end joint stops being reliable.
   */
  private directionTarget(observation: CanonicalObservation, bone: number): void {
    const o = bone * 4;
    parentWorld.fromArray(this.world, BONE_PARENT[bone] * 4);
    segmentWorld.fromArray(this.databaseLocal, o).premultiply(parentWorld);
    sensedWorld.fromArray(observation.worldRotations, o);
    segmentDirection.fromArray(REST_END_SITES, bone * 3).normalize();
    sensedDirection.copy(segmentDirection).applyQuaternion(sensedWorld);
    segmentDirection.applyQuaternion(segmentWorld);
    directionSwing.setFromUnitVectors(segmentDirection, sensedDirection);
    segmentWorld.premultiply(directionSwing).premultiply(parentWorld.invert());
    segmentWorld.toArray(this.target, o);
  }

  private clipStartOf(frame: number): number {
    const segment = this.segment;
    const clip = this.frames.database.segmentRanges[segment * 3 + 2];
    return frame >= 0 && clip >= 0 ? this.frames.database.clipRanges[clip * 2] : 0;
  }

  /** Output joint positions and world rotations from the final rotations and root. */
  private place(proportions: FillerProportions): void {
    forwardKinematics(this.rotations, this.rootPosition, proportions.offsets, this.positions, this.world);
  }

  private applyFootLock(observation: CanonicalObservation, proportions: FillerProportions, dt: number): void {
    const legsFromSegment = !observation.boneSensed[BONE_INDEX.leftUpperLeg] || !observation.boneSensed[BONE_INDEX.rightUpperLeg];
    if (!legsFromSegment) {
      this.footLock.reset();
      return;
    }
    // The lock's stretch is measured against the segment's legs as played (footLock.ts).
    this.footLock.apply(this.frames.contacts(this.frame), observation.boneSensed, this.rotations, this.rootPosition, proportions.offsets, dt, this.positions, this.databaseLocal);
  }

  /** Body-space output rotations, newest first, for the connection cost. */
  private pushHistory(): void {
    const size = BONE_COUNT * 4;
    this.history.copyWithin(size, 0, (CONNECTION_HISTORY - 1) * size);
    const world = this.world;
    copyQuaternionsFlat(this.rotations, 0, world, 0, 1);
    for (let b = 1; b < BONE_COUNT; b++) multiplyQuaternionsFlat(world, BONE_PARENT[b] * 4, this.rotations, b * 4, world, b * 4);
    const heading = headingOf(this.world, BONE_INDEX.hips * 4);
    for (let b = 0; b < BONE_COUNT; b++) removeHeading(this.world, b * 4, heading, this.history, b * 4);
    this.historyCount = Math.min(CONNECTION_HISTORY, this.historyCount + 1);
  }
}

const jointOffset = new Vector3();
const parentRotation = new Quaternion();
const headSite = new Vector3();
const headRotation = new Quaternion();

/** The sensed head (the centre of the head) less its site offset (scaled) turned by the head's sensed world rotation, into `out` [3]. */
function headSiteTarget(observation: CanonicalObservation, scale: number, out: Float32Array): void {
  headRotation.fromArray(observation.worldRotations as unknown as number[], BONE_INDEX.head * 4);
  headSite.set(SENSOR_SITE_OFFSETS[SENSOR_INDEX.head * 3], SENSOR_SITE_OFFSETS[SENSOR_INDEX.head * 3 + 1], SENSOR_SITE_OFFSETS[SENSOR_INDEX.head * 3 + 2]).multiplyScalar(scale).applyQuaternion(headRotation);
  const h = SENSOR_INDEX.head * 3;
  for (let c = 0; c < 3; c++) out[c] = observation.jointPositions[h + c] - headSite.getComponent(c);
}

/** positions[bone] = positions[parent] + world[parent] · offsets[bone] (metres). */
function drawnJoint(world: Float32Array, parent: number, offsets: Float32Array, bone: number, positions: Float32Array): void {
  parentRotation.fromArray(world as unknown as number[], parent * 4);
  jointOffset.fromArray(offsets as unknown as number[], bone * 3).applyQuaternion(parentRotation);
  for (let c = 0; c < 3; c++) positions[bone * 3 + c] = positions[parent * 3 + c] + jointOffset.getComponent(c);
}
