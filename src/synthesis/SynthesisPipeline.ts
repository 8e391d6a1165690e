import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../skeleton/forwardKinematics';
import { PRIVACY_KEEP, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition } from '../skeleton/sensorSpace';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { DEFAULT_SYNTHESIS_CONFIG, type SynthesisConfig } from '../worker/messages';
import { BodyProportions } from './bodyProportions';
import { HoldFiller } from './holdFiller';
import type { PoseFiller } from './poseFiller';
import { ReliabilityEstimator } from './reliability/ReliabilityEstimator';
import type { ReliabilityOptions } from './reliability/reliabilityOptions';
import { createSensorFrame, type SensorFrame } from './sensorFrame';
import { OneEuroFilter, type OneEuroSettings } from './oneEuroFilter';
import { Synthesizer } from './Synthesizer';
import { createCanonicalObservation, toCanonical, type CanonicalObservation } from './toCanonical';

/** What the pipeline produces per frame. Buffers are owned by the pipeline and rewritten by every frame. */
export interface PipelineOutput {
  /** [15×3] mm, sensor space: where the output pose puts the 15 sensor joints (FK with the person's proportions). */
  predictedPositions: Float32Array;
  /** [15] 1 = taken from the sensor (reliable). */
  jointReliable: Uint8Array;
  /** [3] canonical metres: the output hips position. */
  rootPosition: Float32Array;
  /** [B×4] canonical local rotations, x,y,z,w. */
  rotations: Float32Array;
  /** [B] SOURCE_SENSOR | SOURCE_REPLACED | SOURCE_NEVER_SENSED. */
  boneSource: Uint8Array;
  /** Segment filling the unreliable bones, or −1. */
  segment: number;
}

/** Which filler completes the pose: the segment synthesis (default) or the interim hold-last-value filler. */
export type FillerKind = 'segments' | 'hold';

export interface PipelineOptions {
  filler: FillerKind;
  reliability: Partial<ReliabilityOptions>;
}

/**
 * Smoothing of the reliable joints before they drive the pose (positions in mm, so beta is in
 * Hz per mm/s): sensor noise grows with distance and its third difference (the jitter metric)
 * is ten to twenty times that of real motion. Three One Euro stages in cascade, each at 2 Hz for
 * a still joint and 6 Hz at 1 m/s, roll the noise off steeply while keeping the lag of a fast
 * gesture small. Measured on the eval fixtures (jitter / truth jitter, mpjpe): one stage at 1 Hz
 * 3.7×, 24.9 mm on eval-clean; two stages at 1 Hz 1.31×, 25.9 mm; three stages at 2 Hz 1.06×,
 * 26.6 mm (eval-jumps 1.5×, eval-mixed 0.76×). Lower cutoffs lag gestures more than they help.
 */
export const SENSOR_SMOOTHING: Readonly<OneEuroSettings> = Object.freeze({ minCutoff: 2, beta: 0.004, derivativeCutoff: 1 });
/** Filters in cascade: two first-order stages roll noise off twice as steeply for the same lag. */
export const SENSOR_SMOOTHING_STAGES = 3;

/** Frame interval assumed for the first frame and after a gap, seconds (NiTE2 runs at 30 fps). */
const DEFAULT_DT = 1 / 30;
/** Longest interval still treated as continuous motion, seconds. */
const MAX_DT = 0.5;

/**
 * The per-frame work of the synthesis worker, and exactly what `npm run eval` runs:
 *  1. reliability of the 15 sensor joints (ReliabilityEstimator, method.md §2.2), which also
 *     learns the person's proportions;
 *  2. the canonical observation of the reliable joints only;
 *  3. the filler (segment synthesis, §2.4) completes the pose;
 *  4. forward kinematics of the output with the person's proportions gives the predicted
 *     positions of the 15 sensor joints, mm in sensor space (what the evaluation scores).
 * In privacy mode only the joints privacy lets through may be reliable; the body is synthesized.
 * Never reads truth; allocates nothing per frame.
 */
export class SynthesisPipeline {
  readonly reliability: ReliabilityEstimator;
  readonly proportions: BodyProportions;
  /** The filler in use. */
  readonly filler: PoseFiller;
  /** 'segments' or 'hold'. */
  readonly fillerKind: FillerKind;
  /** Wall time of the last frame's stages, ms (performance.now; for the overlay and the evaluation). */
  readonly timings = { reliabilityMs: 0, fillerMs: 0 };

  private config: SynthesisConfig;
  private readonly output: PipelineOutput;
  private readonly usable = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly reliable = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly allObservation: CanonicalObservation = createCanonicalObservation();
  private readonly reliableObservation: CanonicalObservation = createCanonicalObservation();
  private readonly bonePositions = new Float32Array(BONE_COUNT * 3);
  private readonly boneWorld = new Float32Array(BONE_COUNT * 4);
  private readonly canonicalJoints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private lastT = Number.NaN;
  private readonly smoothed: SensorFrame = createSensorFrame();
  private readonly smoothing = Array.from({ length: SENSOR_SMOOTHING_STAGES }, () => new OneEuroFilter(SENSOR_JOINT_COUNT, { ...SENSOR_SMOOTHING }));

  constructor(database: SegmentDatabase, config: Partial<SynthesisConfig> = {}, options: Partial<PipelineOptions> = {}) {
    this.proportions = new BodyProportions();
    this.reliability = new ReliabilityEstimator(database, options.reliability, this.proportions);
    this.fillerKind = options.filler ?? 'segments';
    this.filler = this.fillerKind === 'hold' ? new HoldFiller() : new Synthesizer(database, config);
    this.config = { ...DEFAULT_SYNTHESIS_CONFIG, ...config };
    this.output = {
      predictedPositions: new Float32Array(SENSOR_JOINT_COUNT * 3),
      jointReliable: new Uint8Array(SENSOR_JOINT_COUNT),
      rootPosition: this.filler.rootPosition,
      rotations: this.filler.rotations,
      boneSource: this.filler.boneSource,
      segment: -1,
    };
  }

  /** Changes privacy, K or the half-life; takes effect with the next frame. Throws RangeError for bad values. */
  configure(config: Partial<SynthesisConfig>): void {
    this.filler.configure(config);
    this.config = { ...this.config, ...config };
  }

  /** Forgets the person and the motion (a new user). */
  reset(): void {
    this.reliability.reset();
    this.filler.reset();
    for (const stage of this.smoothing) stage.reset();
    this.lastT = Number.NaN;
  }

  /**
   * One sensor frame at time t (ms, the recording's `t`). Returns the output (owned by the
   * pipeline, valid until the next call).
   */
  processFrame(frame: SensorFrame, t: number): PipelineOutput {
    const elapsed = (t - this.lastT) / 1000;
    const dt = elapsed > 0 && elapsed <= MAX_DT ? elapsed : DEFAULT_DT;
    this.lastT = t;

    const started = performance.now();
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.usable[j] = frame.confidences[j] > 0 ? 1 : 0;
    toCanonical(frame, this.usable, this.allObservation);
    const reliable = this.reliability.update(frame, this.allObservation, dt);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.reliable[j] = reliable[j] === 1 && (!this.config.privacy || PRIVACY_KEEP[j] === 1) ? 1 : 0;
    const judged = performance.now();

    // The reliable joints, smoothed, drive the pose; a joint that was not reliable restarts its filter.
    const smoothed = this.smoothed;
    smoothed.confidences.set(frame.confidences);
    smoothed.orientations.set(frame.orientations);
    smoothed.orientationConfidences.set(frame.orientationConfidences);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (this.reliable[j]) {
        this.smoothing[0].filter(j, frame.positions, smoothed.positions, dt);
        for (let stage = 1; stage < this.smoothing.length; stage++) this.smoothing[stage].filter(j, smoothed.positions, smoothed.positions, dt);
      } else {
        for (const stage of this.smoothing) stage.reset(j);
        for (let c = 0; c < 3; c++) smoothed.positions[j * 3 + c] = frame.positions[j * 3 + c];
      }
    }
    toCanonical(smoothed, this.reliable, this.reliableObservation);
    this.filler.step(this.reliableObservation, this.reliable, this.proportions, dt);
    this.timings.reliabilityMs = judged - started;
    this.timings.fillerMs = performance.now() - judged;

    const out = this.output;
    forwardKinematics(this.filler.rotations, this.filler.rootPosition, this.proportions.offsets, this.bonePositions, this.boneWorld);
    sensorJointPositions(this.bonePositions, this.boneWorld, this.canonicalJoints, this.proportions.scale);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) canonicalToSensorPosition(this.canonicalJoints, j * 3, out.predictedPositions, j * 3);
    out.jointReliable.set(this.reliable);
    out.segment = this.filler.segment;
    return out;
  }
}
