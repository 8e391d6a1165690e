import { BONE_COUNT, BONE_PARENT } from '../../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SegmentDatabase } from '../../database/SegmentDatabase';
import { BodyProportions } from '../bodyProportions';
import type { SensorFrame } from '../sensorFrame';
import type { CanonicalObservation } from '../toCanonical';
import { bodyCentre } from './bodyMotion';
import { jointNoiseSigma } from './depthNoise';
import { boneLengthCue, CANONICAL_EDGE_LENGTHS, EDGE_COUNT, EDGE_JOINTS, EDGE_NAMES, EdgeLengths } from './boneLengthCue';
import { legChainCue, legChainDistance } from './legChainCue';
import { boneDirections } from './boneDirections';
import { continuityCue, type ContinuityLimits } from './continuityCue';
import { buildCoverageDistance, COVERAGE_CELL_ANGLE, coverageCue } from './coverageCue';
import { edgeBlame } from './edgeBlame';
import { hierarchyCue } from './hierarchyCue';
import { HingeMemory, hingeCue } from './hingeCue';
import { Hysteresis } from './hysteresis';
import { interferenceCue, mergedArmCue } from './interferenceCue';
import { JumpMemory, jumpCue, releaseSettledJumps, type JumpSettings } from './jumpCue';
import { SwapMemory, swapCue, type SwapSettings } from './swapCue';
import { BONE_EDGE, BONE_EDGE_ANY, BONE_JOINTS, COVERAGE_BLAME, LEFT_FOREARM_EDGE, PARENT_EDGE, RIGHT_FOREARM_EDGE, TRUNK_OF } from './reliabilityTables';
import { observedLocalRotations } from './localRotations';
import { DEFAULT_RELIABILITY_OPTIONS, type ReliabilityOptions } from './reliabilityOptions';
import { reliabilityPriors, type ReliabilityPriors } from './reliabilityPriors';
import { TRACKING_CANDIDATE, trackingCue } from './trackingCue';

/**
 * The last frame's result of every cue, for the overlay and the tests. Layouts: [15] per sensor
 * joint (NiTE2 order), [B] per canonical bone, [E] per length edge (boneLengthCue.ts EDGE_JOINTS).
 * Scores: 0 = fine, ≥ 1 = the cue fails.
 */
export interface ReliabilityCues {
  /** [15] (a) TRACKING_UNUSABLE / TRACKING_INFERRED / TRACKING_CANDIDATE. */
  readonly tracking: Uint8Array;
  /** [B] (b) angular speed of the local rotation over its limit. */
  readonly speed: Float32Array;
  /** [B] (b) angular acceleration over its limit. */
  readonly acceleration: Float32Array;
  /** [15] (b) displacement relative to the body over its limit; 2 while a jump lasts. */
  readonly jump: Float32Array;
  /** [15] (f) 2 while the joint's mirror pair is swapped left/right. */
  readonly swap: Float32Array;
  /** [B] (c) distance of the bone direction from the covered cells, in (dilation + 1) cells. */
  readonly coverage: Float32Array;
  /** [B] (c) octahedral cell of the bone direction, or −1. */
  readonly coverageCell: Int16Array;
  /** [E] (c) edge length outside its band, in tolerances. */
  readonly length: Float32Array;
  /** [E] edge score: the larger of its length score and its bone's continuity scores. */
  readonly edge: Float32Array;
  /** [15] the edge scores blamed on each joint (edgeBlame.ts). */
  readonly blame: Float32Array;
  /** [15] (c) coverage scores of the bones each joint places. */
  readonly pose: Float32Array;
  /** [15] (c) the hinge's coverage score on an end joint pulled in by a wrong bend (hingeCue.ts). */
  readonly hinge: Float32Array;
  /** [15] (d) capsule radius over distance (≥ 1 = inside the torso or hips). */
  readonly interference: Float32Array;
  /** [15] (c) knee or foot outside the leg chain's range of motion (legChainCue.ts). */
  readonly legChain: Float32Array;
  /** [15] (e) score inherited from the parent. */
  readonly hierarchy: Float32Array;
  /** [15] combined score the hysteresis sees (Infinity for an inferred or unusable joint). */
  readonly score: Float32Array;
}

/** Edges of the thigh and shin of each leg (left, right), for the leg lengths of legChainCue. */
const LEG_EDGES = ['left', 'right'].map((side) => [EDGE_NAMES.indexOf(`${side}Hip–${side}Knee`), EDGE_NAMES.indexOf(`${side}Knee–${side}Foot`)]);

/** Score given to joints that are not candidates (inferred or unusable): they can never pass. */
const NOT_A_CANDIDATE = Infinity;

/**
 * Per-frame reliability of the 15 sensor joints (method.md §2.2): which sensed joints the output
 * may take as they are (M_conf). Combines the cues (a)–(f), each in its own file, and keeps the
 * state they need between frames. It also maintains the person's body proportions (and the
 * learned edge lengths) from the joints it finds reliable. Allocates nothing per frame.
 */
export class ReliabilityEstimator {
  /** Last frame's cue results. */
  readonly cues: ReliabilityCues;
  /** The person's proportions, learned from the reliable joints (shared with the pipeline). */
  readonly proportions: BodyProportions;
  /** The options in use. */
  readonly options: ReliabilityOptions;

  private readonly database: SegmentDatabase;
  // Settings objects of the cues, built once (the per-frame path allocates nothing).
  private readonly continuitySettings: ContinuityLimits;
  private readonly jumpSettings: JumpSettings;
  private readonly swapSettings: SwapSettings;
  private readonly priors: ReliabilityPriors;
  private readonly coverageDistance: Uint8Array;
  private readonly legChainDistance: Uint8Array;
  private readonly legLengths = new Float32Array(2);
  private readonly edgeLengths = new EdgeLengths();
  private readonly jumpMemory = new JumpMemory();
  private readonly swapMemory = new SwapMemory();
  private readonly hingeMemory = new HingeMemory();
  private readonly exchanged = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly returned = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly cleared = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly jumping = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly released = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly steady = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly hysteresis = new Hysteresis();
  private readonly candidate = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly local = new Float32Array(BONE_COUNT * 4);
  private readonly localValid = new Uint8Array(BONE_COUNT);
  private readonly trusted = new Uint8Array(BONE_COUNT);
  private readonly covered = new Uint8Array(BONE_COUNT);
  private readonly noiseCells = new Float32Array(BONE_COUNT);
  private readonly direction = new Float32Array(BONE_COUNT * 3);
  private readonly previousDirection = new Float32Array(BONE_COUNT * 3);
  private readonly previousTrusted = new Uint8Array(BONE_COUNT);
  private readonly omega = new Float32Array(BONE_COUNT * 3);
  private readonly omegaValid = new Uint8Array(BONE_COUNT);
  private readonly speedFloor = new Float32Array(BONE_COUNT);
  private readonly accelerationFloor = new Float32Array(BONE_COUNT);
  private readonly limitScale = new Float32Array(BONE_COUNT).fill(1);
  private readonly placement = new Float32Array(SENSOR_JOINT_COUNT);
  private readonly centre = new Float64Array(3);
  private readonly previousCentre = new Float64Array(3);
  private readonly previousPositions = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private readonly previousCandidate = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly reliableRun = new Int32Array(SENSOR_JOINT_COUNT);

  constructor(database: SegmentDatabase, options: Partial<ReliabilityOptions> = {}, proportions: BodyProportions = new BodyProportions()) {
    this.database = database;
    this.options = { ...DEFAULT_RELIABILITY_OPTIONS, ...options };
    this.proportions = proportions;
    this.priors = reliabilityPriors(database);
    this.coverageDistance = buildCoverageDistance(database.coverage, this.options.coverageMinCount);
    this.legChainDistance = legChainDistance(database);
    const o = this.options;
    this.continuitySettings = { limits: database.limits, speedMargin: o.speedMargin, accelerationMargin: o.accelerationMargin, speedFloor: this.speedFloor, accelerationFloor: this.accelerationFloor, limitScale: this.limitScale };
    this.jumpSettings = {
      limits: this.priors.jumpLimits,
      limitFps: database.fps,
      margin: o.jumpMargin,
      noiseSigmas: o.jumpNoiseSigmas,
      absolute: o.jumpAbsolute,
      returnFraction: o.jumpReturnFraction,
      maxFrames: o.jumpMaxFrames,
      referenceFrames: o.jumpReferenceFrames,
    };
    this.swapSettings = { minimumSeparation: o.swapSeparation, crossedFraction: o.swapCrossedFraction, maxFrames: o.swapMaxFrames };
    this.cues = {
      tracking: new Uint8Array(SENSOR_JOINT_COUNT),
      speed: new Float32Array(BONE_COUNT),
      acceleration: new Float32Array(BONE_COUNT),
      jump: new Float32Array(SENSOR_JOINT_COUNT),
      swap: new Float32Array(SENSOR_JOINT_COUNT),
      coverage: new Float32Array(BONE_COUNT),
      coverageCell: new Int16Array(BONE_COUNT),
      length: new Float32Array(EDGE_COUNT),
      edge: new Float32Array(EDGE_COUNT),
      blame: new Float32Array(SENSOR_JOINT_COUNT),
      pose: new Float32Array(SENSOR_JOINT_COUNT),
      hinge: new Float32Array(SENSOR_JOINT_COUNT),
      interference: new Float32Array(SENSOR_JOINT_COUNT),
      legChain: new Float32Array(SENSOR_JOINT_COUNT),
      hierarchy: new Float32Array(SENSOR_JOINT_COUNT),
      score: new Float32Array(SENSOR_JOINT_COUNT),
    };
    this.reset();
  }

  /** Length (m) of the edge between a bone's defining joints (learned, or the canonical guess), at least 5 cm. */
  private boneLength(bone: number): number {
    const e = BONE_EDGE_ANY[bone];
    return Math.max(0.05, e >= 0 ? this.edgeLengths.current(e, this.proportions.scale) : 0.2 * this.proportions.scale);
  }

  /** Forgets the person and every frame seen (a new user). */
  reset(): void {
    this.proportions.reset();
    this.edgeLengths.reset();
    this.jumpMemory.reset();
    this.swapMemory.reset();
    this.hingeMemory.reset();
    this.hysteresis.reset();
    this.previousTrusted.fill(0);
    this.omegaValid.fill(0);
    this.previousCandidate.fill(0);
    this.reliableRun.fill(0);
  }

  /**
   * One frame. `frame`: the sensor frame; `observation`: toCanonical(frame, usable, obs) with
   * usable = present && pc > 0; `dt`: seconds since the previous frame. Returns [15] 1 = reliable
   * (a view owned by the estimator, valid until the next call).
   */
  update(frame: SensorFrame, observation: CanonicalObservation, dt: number): Uint8Array {
    const o = this.options;
    const cues = this.cues;
    const positions = observation.jointPositions;
    const candidate = this.candidate;

    // (a) tracking state.
    trackingCue(frame, o.candidateConfidence, cues.tracking);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) candidate[j] = cues.tracking[j] === TRACKING_CANDIDATE ? 1 : 0;
    const coreCount = bodyCentre(positions, candidate, this.centre);
    // Distance from the sensor (canonical z = −sensor z); 2.5 m when no core joint is seen.
    const depth = coreCount > 0 ? -this.centre[2] : 2.5;

    // Local rotations of the bones whose defining joints are candidates.
    observedLocalRotations(observation, this.priors.meanLocal, this.local, this.localValid);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const a = BONE_JOINTS[bone * 2];
      const b = BONE_JOINTS[bone * 2 + 1];
      this.trusted[bone] = 0;
      if (this.localValid[bone] === 1 && a >= 0 && candidate[a] === 1 && candidate[b] === 1) this.trusted[bone] = 1;
    }

    // (b) continuity of rotations and positions. Noise floors: an end joint off by σ turns a
    // bone of length L by σ/L radians, and the parent's frame turns by σ/L_parent, per frame
    // (speed) and per frame² (acceleration).
    const sigma = jointNoiseSigma(depth);
    const perFrame = dt > 0 ? 1 / dt : this.database.fps;
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const parent = BONE_PARENT[bone];
      const angle = sigma / this.boneLength(bone) + (parent >= 0 ? sigma / this.boneLength(parent) : 0);
      this.speedFloor[bone] = o.speedNoiseSigmas * angle * perFrame;
      // The database's limits are for its own bone lengths; a shorter bone of this person and tracker turns faster.
      const e = BONE_EDGE_ANY[bone];
      this.limitScale[bone] = e >= 0 ? Math.max(1, (CANONICAL_EDGE_LENGTHS[e] * this.proportions.scale) / this.boneLength(bone)) : 1;
      this.accelerationFloor[bone] = o.accelerationNoiseSigmas * angle * perFrame * perFrame;
    }
    boneDirections(this.local, this.trusted, this.direction);
    continuityCue(this.direction, this.trusted, this.previousDirection, this.previousTrusted, this.omega, this.omegaValid, dt, this.continuitySettings, cues.speed, cues.acceleration);
    swapCue(positions, this.centre, this.previousPositions, this.previousCentre, candidate, this.previousCandidate, this.swapSettings, this.swapMemory, cues.swap, this.exchanged);
    jumpCue(positions, this.centre, this.previousPositions, this.previousCentre, candidate, this.reliableRun, this.previousCandidate, this.exchanged, dt, depth, this.jumpSettings, this.jumpMemory, cues.jump, this.returned);

    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.steady[j] = candidate[j] === 1 && cues.jump[j] < 1 && cues.swap[j] < 1 ? 1 : 0;

    // (c) pose constraints: directions the stored motion shows, and the person's bone lengths.
    // A limb's direction is only meaningful in a measured trunk frame (not in privacy mode's guess),
    // and says nothing new when one of its joints has jumped or swapped (that explains it).
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.jumping[j] = cues.jump[j] >= 1 || cues.swap[j] >= 1 ? 1 : 0;
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const a = BONE_JOINTS[bone * 2];
      const b = BONE_JOINTS[bone * 2 + 1];
      const explained = a >= 0 && (this.jumping[a] === 1 || this.jumping[b] === 1);
      this.covered[bone] = this.trusted[bone] === 1 && !explained && (TRUNK_OF[bone] < 0 || this.trusted[TRUNK_OF[bone]] === 1) ? 1 : 0;
    }
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      this.noiseCells[bone] = (o.coverageNoiseSigmas * sigma * Math.SQRT2) / this.boneLength(bone) / COVERAGE_CELL_ANGLE;
    }
    coverageCue(this.direction, this.covered, this.coverageDistance, o.coverageDilation, this.noiseCells, cues.coverage, cues.coverageCell);
    cues.pose.fill(0);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const score = cues.coverage[bone];
      if (score === 0) continue;
      for (let k = 0; k < 2; k++) {
        const joint = COVERAGE_BLAME[bone * 2 + k];
        if (joint >= 0 && score > cues.pose[joint]) cues.pose[joint] = score;
      }
    }
    hingeCue(positions, cues.coverage, this.covered, candidate, o.hingeShortening, this.hingeMemory, cues.hinge);
    this.edgeLengths.calibrate(positions, this.steady, this.proportions.scale, cues.length);
    boneLengthCue(positions, candidate, this.edgeLengths, this.proportions.scale, depth, o.lengthTolerance, o.lengthNoiseSigmas, cues.length);
    for (let side = 0; side < 2; side++) {
      this.legLengths[side] = this.edgeLengths.current(LEG_EDGES[side][0], this.proportions.scale) + this.edgeLengths.current(LEG_EDGES[side][1], this.proportions.scale);
    }
    legChainCue(positions, this.steady, this.legLengths, this.legChainDistance, o.legChainDilation, cues.legChain);
    // A jump whose joint fits its neighbours' lengths again is over (released jumps fail this
    // frame still; the hysteresis asks for returnFrames passing frames after it).
    if (o.jumpReleaseWhenSettled === 1) releaseSettledJumps(EDGE_JOINTS, cues.length, candidate, o.returnLevel, this.jumpMemory, this.released);
    for (let e = 0; e < EDGE_COUNT; e++) cues.edge[e] = cues.length[e];
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const e = BONE_EDGE[bone];
      if (e < 0) continue;
      cues.edge[e] = Math.max(cues.edge[e], cues.speed[bone], cues.acceleration[bone]);
    }
    edgeBlame(EDGE_JOINTS, cues.edge, candidate, this.jumping, cues.blame);

    // (d) interference with the torso and hips (a jumped joint is explained already).
    interferenceCue(positions, this.steady, this.proportions.scale, o, cues.interference);
    mergedArmCue(cues.interference, candidate, this.jumping, cues.length[LEFT_FOREARM_EDGE], cues.length[RIGHT_FOREARM_EDGE]);

    // (e) hierarchy: children that moved with a misplaced parent.
    // Sources for the hierarchy: a parent misplaced WITH its surroundings (a broken bone that is not
    // a one-joint jump, an arm inside the body). A jump moves one joint alone, and a wrong hinge
    // angle leaves the end joint where it is, so neither says anything about the child.
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      this.placement[j] = Math.max(this.jumping[j] === 1 ? 0 : cues.blame[j], cues.interference[j]);
    }
    hierarchyCue(this.placement, PARENT_EDGE, cues.length, candidate, cues.hierarchy);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      cues.score[j] = candidate[j] === 1 ? Math.max(cues.jump[j], cues.swap[j], cues.blame[j], cues.interference[j], cues.pose[j], cues.hinge[j], cues.legChain[j], cues.hierarchy[j]) : NOT_A_CANDIDATE;
      this.cleared[j] = this.returned[j] === 1 || this.exchanged[j] === 1 ? 1 : 0;
    }

    // (f) hysteresis.
    const reliable = this.hysteresis.update(candidate, cues.score, this.cleared, o);

    // Learn the person from what is reliable; keep this frame for the next one.
    this.proportions.update(positions, reliable);
    this.edgeLengths.learn(positions, reliable, this.proportions.scale);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const a = BONE_JOINTS[bone * 2];
      const b = BONE_JOINTS[bone * 2 + 1];
      this.previousTrusted[bone] = this.trusted[bone] === 1 && reliable[a] === 1 && reliable[b] === 1 ? 1 : 0;
      if (this.previousTrusted[bone] === 0) this.omegaValid[bone] = 0;
    }
    this.previousDirection.set(this.direction);
    this.previousPositions.set(positions);
    this.previousCentre.set(this.centre);
    this.previousCandidate.set(candidate);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.reliableRun[j] = reliable[j] === 1 ? this.reliableRun[j] + 1 : 0;
    return reliable;
  }
}
