import type { SegmentDatabase } from '../database/SegmentDatabase';
import type { RecordedUser } from '../recording/recordingTypes';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { SynthesisPipeline, type PipelineOptions } from '../synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { EvaluationError } from './EvaluationError';
import type { EvaluationSettings } from './evaluateRecording';
import { HoldBaseline } from './holdBaseline';
import { InputJitterHistory } from './InputJitterHistory';
import { JitterHistory } from './JitterHistory';
import { LagAccumulator } from './LagAccumulator';
import { METHOD_NAMES, type MethodName } from './methodNames';
import { MetricsAccumulator } from './MetricsAccumulator';
import { RawBaseline } from './rawBaseline';
import { RestBaseline } from './restBaseline';
import { StandingBaseline } from './standingBaseline';
import { databaseStandingPose } from './standingPose';
import { TakeMetricsAccumulator } from './TakeMetricsAccumulator';

/** The scores of one user over one recording. */
export interface UserScores {
  readonly methods: Record<MethodName, MetricsAccumulator>;
  /** The metrics that need no truth (`--without-truth` runs only; null otherwise). */
  readonly takes: Record<MethodName, TakeMetricsAccumulator> | null;
  /** Frames in which the user was there to score. */
  readonly scoredFrames: number;
}

/** Where a frame comes from, for the messages of the errors it causes. */
export interface FramePlace {
  readonly file: string;
  /** 1-based line of the frame in the file. */
  readonly line: number;
  /** Index of the scored user in the frame's `users` (−1 when the frame has none to score). */
  readonly index: number;
}

/**
 * Everything that follows one person through a recording: their own pipeline (the code the
 * browser worker runs), the baselines, the jitter histories and the accumulators. Nothing is
 * shared between scorers, so two people in one recording never see each other's state.
 * Call begin() per recording, then addFrame() for every frame in time order (with the user, or
 * null when the frame has none to score: the methods run on an empty frame, as for a frame
 * without users), then finish().
 */
export class UserScorer {
  readonly pipeline: SynthesisPipeline;
  /** Wall time (ms) of the reliability stage of every frame so far (inside the synthesis time). */
  readonly reliabilityTimes: number[] = [];
  /** The synthesis's lag behind the truth over every recording so far (reliable joints only). */
  readonly lag = new LagAccumulator();
  private readonly baselines: BaselineMethod[];
  private readonly frame = createSensorFrame();
  private readonly truth = new Float64Array(SENSOR_JOINT_COUNT * 3);
  private readonly unusable = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly corrupt = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly candidate = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly rejected = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly never = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly taken = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly histories: Record<MethodName | 'truth', JitterHistory> = {
    synthesis: new JitterHistory(),
    raw: new JitterHistory(),
    hold: new JitterHistory(),
    rest: new JitterHistory(),
    standing: new JitterHistory(),
    truth: new JitterHistory(),
  };
  private readonly inputHistory = new InputJitterHistory();
  private fps = 30;
  private methods = createMethods();
  private takes: Record<MethodName, TakeMetricsAccumulator> | null = null;
  private scored = 0;
  /** Decided by the first scored frame: a recording has truth in every frame or in none. */
  private hasTruth: boolean | null = null;
  private firstScoredLine = 0;

  constructor(
    database: SegmentDatabase,
    options: Partial<PipelineOptions> = {},
    private readonly settings: EvaluationSettings = { withoutTruth: false },
  ) {
    this.pipeline = new SynthesisPipeline(database, {}, options);
    this.baselines = [new RawBaseline(), new HoldBaseline(), new RestBaseline(), new StandingBaseline(standingPoseOf(database))];
  }

  /** Starts a recording (a new person for the pipeline) at `fps` frames per second. */
  begin(fps: number): void {
    this.fps = fps;
    this.methods = createMethods();
    this.takes = this.settings.withoutTruth
      ? { synthesis: new TakeMetricsAccumulator(), raw: new TakeMetricsAccumulator(), hold: new TakeMetricsAccumulator(), rest: new TakeMetricsAccumulator(), standing: new TakeMetricsAccumulator() }
      : null;
    this.scored = 0;
    this.hasTruth = null;
    this.firstScoredLine = 0;
    this.pipeline.reset();
    for (const baseline of this.baselines) baseline.reset();
    for (const history of Object.values(this.histories)) history.reset();
    this.inputHistory.reset();
    this.lag.interrupt();
  }

  /**
   * Runs one frame at time t (ms) through every method and scores `user` against its truth
   * (never read before the methods have run). Throws EvaluationError NO_TRUTH or PARTIAL_TRUTH
   * (see EvaluationRun.evaluate) naming `place`.
   */
  addFrame(t: number, user: RecordedUser | null, place: FramePlace): void {
    const { methods, takes, fps } = this;
    sensorFrameFromUser(user, this.frame);
    let started = performance.now();
    const output = this.pipeline.processFrame(this.frame, t);
    methods.synthesis.addTime(performance.now() - started);
    this.reliabilityTimes.push(this.pipeline.timings.reliabilityMs);
    for (const baseline of this.baselines) {
      started = performance.now();
      baseline.processFrame(this.frame);
      methods[baseline.name].addTime(performance.now() - started);
    }

    if (user === null) {
      // Nothing to score in this frame; jitter needs consecutive scored frames.
      for (const history of Object.values(this.histories)) history.reset();
      this.inputHistory.reset();
      this.lag.interrupt();
      if (takes !== null) for (const name of METHOD_NAMES) takes[name].interrupt(t);
      return;
    }
    const truth = user.truth;
    this.checkTruth(truth !== undefined, place);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (truth !== undefined) for (let c = 0; c < 3; c++) this.truth[j * 3 + c] = truth.positions[j][c];
      this.candidate[j] = this.frame.confidences[j] > 0 ? 1 : 0;
      this.unusable[j] = 1 - this.candidate[j];
      this.corrupt[j] = 0;
      this.rejected[j] = this.candidate[j] === 1 && output.jointReliable[j] === 0 ? 1 : 0;
    }
    if (truth !== undefined) for (const joint of truth.corrupt) this.corrupt[joint] = 1;
    const scoredTruth = truth === undefined ? null : this.truth;
    this.scored++;

    methods.synthesis.addFrame(output.predictedPositions, scoredTruth, this.unusable, this.corrupt, this.candidate, this.rejected);
    if (scoredTruth !== null) {
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) this.taken[j] = this.candidate[j] === 1 && this.rejected[j] === 0 ? 1 : 0;
      this.lag.addFrame(output.predictedPositions, scoredTruth, this.taken);
    }
    for (const baseline of this.baselines) methods[baseline.name].addFrame(baseline.predicted, scoredTruth, this.unusable, this.corrupt, this.candidate, this.never);

    // The truth stream is empty without truth; the methods' own jitter needs none.
    const truthJitter = scoredTruth === null ? -1 : this.histories.truth.push(scoredTruth, fps);
    const synthesisJitter = this.histories.synthesis.push(output.predictedPositions, fps);
    if (synthesisJitter >= 0) methods.synthesis.addJitter(synthesisJitter, truthJitter >= 0 ? truthJitter : null);
    for (const baseline of this.baselines) {
      const jitter = this.histories[baseline.name].push(baseline.predicted, fps);
      if (jitter >= 0) methods[baseline.name].addJitter(jitter, truthJitter >= 0 ? truthJitter : null);
    }

    if (takes !== null) {
      const input = this.frame.positions;
      takes.synthesis.addFrame(t, output.predictedPositions, input, this.candidate, this.rejected);
      for (const baseline of this.baselines) takes[baseline.name].addFrame(t, baseline.predicted, input, this.candidate, this.never);
      const inputJitter = this.inputHistory.push(input, this.candidate, fps);
      for (const name of METHOD_NAMES) takes[name].addInputJitter(inputJitter, this.inputHistory.lastCount);
    }
  }

  /** Ends the recording, whose last frame was at `lastT` ms, and returns the user's scores. */
  finish(lastT: number): UserScores {
    // A stretch still open at the end lasts until the frame that would have followed the last one.
    if (this.takes !== null) for (const name of METHOD_NAMES) this.takes[name].finish(lastT + 1000 / this.fps);
    return { methods: this.methods, takes: this.takes, scoredFrames: this.scored };
  }

  /** A recording has truth in every scored frame or (accepted with --without-truth) in none. */
  private checkTruth(present: boolean, { file, line, index }: FramePlace): void {
    const field = `users[${index}].truth`;
    if (this.hasTruth === null) {
      if (!present && !this.settings.withoutTruth) {
        throw new EvaluationError('NO_TRUTH', `${file}:${line}: ${field}: missing; the evaluation needs ground truth in every frame (a recording from npm run simulate without --no-truth), or give --without-truth to run a take without it`);
      }
      this.hasTruth = present;
      this.firstScoredLine = line;
    } else if (this.hasTruth && !present) {
      throw new EvaluationError('NO_TRUTH', `${file}:${line}: ${field}: missing, but the frames before it have truth; a recording has truth in every frame or in none`);
    } else if (!this.hasTruth && present) {
      throw new EvaluationError('PARTIAL_TRUTH', `${file}:${line}: ${field}: present, but the first scored frame (line ${this.firstScoredLine}) has none; a recording has truth in every frame or in none`);
    }
  }
}

function createMethods(): Record<MethodName, MetricsAccumulator> {
  return {
    synthesis: new MetricsAccumulator(true),
    raw: new MetricsAccumulator(false),
    hold: new MetricsAccumulator(false),
    rest: new MetricsAccumulator(false),
    standing: new MetricsAccumulator(false),
  };
}

/** The database's standing pose, made once per database (every scorer of a run shares it; read only). */
const standingPoses = new WeakMap<SegmentDatabase, Float32Array>();
function standingPoseOf(database: SegmentDatabase): Float32Array {
  let pose = standingPoses.get(database);
  if (pose === undefined) {
    pose = databaseStandingPose(database);
    standingPoses.set(database, pose);
  }
  return pose;
}
