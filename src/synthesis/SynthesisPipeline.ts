import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../skeleton/forwardKinematics';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition } from '../skeleton/sensorSpace';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { DEFAULT_SYNTHESIS_CONFIG, MAX_DT, type SynthesisConfig } from './synthesisConfig';
import { BodyProportions } from './bodyProportions';
import { HoldFiller } from './holdFiller';
import type { PoseFiller } from './poseFiller';
import { ReliabilityEstimator } from './reliability/ReliabilityEstimator';
import type { ReliabilityOptions } from './reliability/reliabilityOptions';
import { createSensorFrame, type SensorFrame } from './sensorFrame';
import { JointSmoothing, type JointSmoothingSettings } from './jointSmoothing';
import { NoiseLevel, REFERENCE_JITTER } from './noiseLevel';
import { SensorSites } from './sensorSites';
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
 * Hz per mm/s). Sensor noise grows with distance, and its third difference (the jitter metric)
 * is ten to twenty times that of real motion. Two smoothings of the same joints:
 *  - OUTPUT_SMOOTHING drives the pose: a causal quadratic fit over the last 9 samples (0.3 s)
 *    follows any motion of constant acceleration with no lag, and two One Euro stages (1 Hz
 *    still, +20 Hz per m/s at the reference noise) take out the residue the fit leaves. The
 *    stages' cutoffs follow the sensor's noise on this person (noiseLevel.ts, NOISE_RESPONSE):
 *    a fixed smoothing good for the quieter draws (clean jitter 1.3–1.4 × the truth's) let
 *    1.9 × through on the noisier ones, and one heavy enough for those lagged the quiet ones
 *    and cost 3 mm everywhere. It lags the truth by ½–¾ frame.
 *  - SELECTION_SMOOTHING only chooses the segments (the k-NN query and the connection cost):
 *    three One Euro stages at 2 Hz (+4 Hz per m/s). A query with less noise finds segments that
 *    fill the unreliable bones better.
 * Both were chosen on held-out recordings; the settings tried and what each measured are in
 * docs/evaluation.md, "Smoothing".
 */
export const OUTPUT_SMOOTHING: Readonly<JointSmoothingSettings> = Object.freeze({
  polynomial: Object.freeze({ window: 9, degree: 2 as const }),
  oneEuro: Object.freeze({ minCutoff: 1, beta: 0.02, derivativeCutoff: 1 }),
  stages: 2,
});
/** The steadier smoothing of the same joints that chooses the segments (see OUTPUT_SMOOTHING). */
export const SELECTION_SMOOTHING: Readonly<JointSmoothingSettings> = Object.freeze({
  polynomial: null,
  oneEuro: Object.freeze({ minCutoff: 2, beta: 0.004, derivativeCutoff: 1 }),
  stages: 3,
});

/**
 * How the output smoothing follows the sensor's noise (noiseLevel.ts): its One Euro cutoffs are
 * scaled by (REFERENCE_JITTER / estimated input jitter)^exponent, within [min, max].
 */
export const NOISE_RESPONSE = Object.freeze({ exponent: 2, min: 0.2, max: 2 });

/**
 * Factor on the output smoothing's cutoffs while no hips and no torso are reliable (privacy mode,
 * a webcam that sees no legs): the whole body then hangs from the sensed neck and shoulders, and
 * their noise shakes everything below them. Chosen on seed base 2000 (privacy, every profile):
 * 1 → 0.5 took the jitter from 1.56–1.63 to 1.29–1.35 × the truth's and the lower body 1–6 mm
 * nearer, for 3 mm more on the eight sent joints; 0.3 reached 1.15–1.19 × but cost 8–10 mm there.
 */
export const HUNG_BODY_CUTOFF_FACTOR = 0.5;

/** Frame interval assumed for the first frame and after a gap, seconds (NiTE2 runs at 30 fps). */
const DEFAULT_DT = 1 / 30;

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
  /** Where this tracker puts its joints on this person (sensorSites.ts). */
  readonly sites = new SensorSites();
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
  private readonly smoothing = new JointSmoothing(SENSOR_JOINT_COUNT, OUTPUT_SMOOTHING);
  /** The sensor's noise on this person (noiseLevel.ts); the output smoothing follows it. */
  readonly noise = new NoiseLevel();
  private readonly selectionFrame: SensorFrame = createSensorFrame();
  private readonly selectionSmoothing = new JointSmoothing(SENSOR_JOINT_COUNT, SELECTION_SMOOTHING);
  private readonly selectionObservation: CanonicalObservation = createCanonicalObservation();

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
    this.smoothing.reset();
    this.noise.reset();
    this.selectionSmoothing.reset();
    this.sites.reset();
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

    // The reliable joints, smoothed, drive the pose; a joint that was not reliable restarts its filters.
    this.noise.update(frame.positions, this.reliable, dt);
    const response = Math.pow(REFERENCE_JITTER / Math.max(this.noise.jitter, 1), NOISE_RESPONSE.exponent);
    const hung = this.reliable[SENSOR_INDEX.torso] !== 1 && this.reliable[SENSOR_INDEX.leftHip] !== 1 && this.reliable[SENSOR_INDEX.rightHip] !== 1;
    this.smoothing.setCutoffScale(Math.min(NOISE_RESPONSE.max, Math.max(NOISE_RESPONSE.min, response)) * (hung ? HUNG_BODY_CUTOFF_FACTOR : 1));
    smoothInto(this.smoothed, frame, this.reliable, this.smoothing, dt);
    smoothInto(this.selectionFrame, frame, this.reliable, this.selectionSmoothing, dt);
    toCanonical(this.smoothed, this.reliable, this.reliableObservation);
    toCanonical(this.selectionFrame, this.reliable, this.selectionObservation);
    this.filler.step(this.reliableObservation, this.reliable, this.proportions, dt, this.selectionObservation);
    this.timings.reliabilityMs = judged - started;
    this.timings.fillerMs = performance.now() - judged;

    const out = this.output;
    forwardKinematics(this.filler.rotations, this.filler.rootPosition, this.proportions.offsets, this.bonePositions, this.boneWorld);
    sensorJointPositions(this.bonePositions, this.boneWorld, this.canonicalJoints, this.proportions.scale);
    if (this.fillerKind === 'segments') {
      this.sites.apply(this.boneWorld, this.canonicalJoints);
      this.sites.learn(this.canonicalJoints, this.reliableObservation.jointPositions, this.reliable, this.filler.boneSource, this.boneWorld);
    }
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) canonicalToSensorPosition(this.canonicalJoints, j * 3, out.predictedPositions, j * 3);
    out.jointReliable.set(this.reliable);
    out.segment = this.filler.segment;
    return out;
  }
}

/** Writes `frame` smoothed by `smoothing` (reliable joints only) into `out`. */
function smoothInto(out: SensorFrame, frame: SensorFrame, reliable: Uint8Array, smoothing: JointSmoothing, dt: number): void {
  out.confidences.set(frame.confidences);
  out.orientations.set(frame.orientations);
  out.orientationConfidences.set(frame.orientationConfidences);
  smoothing.advance(dt);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) smoothing.filter(j, frame.positions, out.positions, dt, reliable[j] === 1);
}
