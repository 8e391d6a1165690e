import { basename } from 'node:path';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { openRecording } from '../recording/readRecordingFile';
import { SynthesisPipeline, type PipelineOptions } from '../synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { EvaluationError } from './EvaluationError';
import { HoldBaseline } from './holdBaseline';
import { InputJitterHistory } from './InputJitterHistory';
import { JitterHistory } from './JitterHistory';
import { LagAccumulator } from './LagAccumulator';
import { MetricsAccumulator } from './MetricsAccumulator';
import { RawBaseline } from './rawBaseline';
import { RestBaseline } from './restBaseline';
import { TakeMetricsAccumulator } from './TakeMetricsAccumulator';

/** The methods of one evaluation run, in report order. */
export const METHOD_NAMES = ['synthesis', 'raw', 'hold', 'rest'] as const;
export type MethodName = (typeof METHOD_NAMES)[number];

/** The scores of one recording. */
export interface RecordingResult {
  /** File name without its folder, as the report shows it. */
  readonly file: string;
  /** Frames read (every frame line). */
  readonly frames: number;
  readonly methods: Record<MethodName, MetricsAccumulator>;
  /** The metrics that need no truth (`--without-truth` runs only; null otherwise). */
  readonly takes: Record<MethodName, TakeMetricsAccumulator> | null;
}

/** How a run treats recordings. */
export interface EvaluationSettings {
  /**
   * Accept recordings without truth (../shared/spec/evaluation.md, `--without-truth`): they are
   * run the same way with every truth-based field null, and every method of every recording
   * gets the TakeMetrics fields.
   */
  readonly withoutTruth: boolean;
}

/**
 * Everything one evaluation run reuses from recording to recording: the pipeline (reset between
 * recordings: each recording is a new person) and the baselines.
 */
export class EvaluationRun {
  readonly pipeline: SynthesisPipeline;
  /** Wall time (ms) of the reliability stage of every frame evaluated so far (inside the synthesis time). */
  readonly reliabilityTimes: number[] = [];
  private readonly baselines: BaselineMethod[] = [new RawBaseline(), new HoldBaseline(), new RestBaseline()];
  private readonly frame = createSensorFrame();
  private readonly truth = new Float64Array(SENSOR_JOINT_COUNT * 3);
  private readonly unusable = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly corrupt = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly candidate = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly rejected = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly never = new Uint8Array(SENSOR_JOINT_COUNT);
  private readonly histories: Record<MethodName | 'truth', JitterHistory> = {
    synthesis: new JitterHistory(),
    raw: new JitterHistory(),
    hold: new JitterHistory(),
    rest: new JitterHistory(),
    truth: new JitterHistory(),
  };
  private readonly inputHistory = new InputJitterHistory();
  /** The synthesis's lag behind the truth, over every recording of the run (reliable joints only). */
  readonly lag = new LagAccumulator();
  private readonly taken = new Uint8Array(SENSOR_JOINT_COUNT);

  constructor(
    database: SegmentDatabase,
    options: Partial<PipelineOptions> = {},
    private readonly settings: EvaluationSettings = { withoutTruth: false },
  ) {
    this.pipeline = new SynthesisPipeline(database, {}, options);
  }

  /**
   * Runs one recording through every method, frame by frame in time order (the pipeline never
   * sees truth), and scores against truth. Rejects with RecordingError for a bad file and with
   * EvaluationError for one that cannot be scored: NO_TRUTH (a frame without truth, unless the
   * run accepts recordings without truth), PARTIAL_TRUTH (truth in some frames only),
   * NO_SCORED_FRAMES.
   */
  async evaluate(file: string): Promise<RecordingResult> {
    const recording = await openRecording(file);
    const fps = recording.header.fps;
    const methods: Record<MethodName, MetricsAccumulator> = {
      synthesis: new MetricsAccumulator(true),
      raw: new MetricsAccumulator(false),
      hold: new MetricsAccumulator(false),
      rest: new MetricsAccumulator(false),
    };
    const takes: Record<MethodName, TakeMetricsAccumulator> | null = this.settings.withoutTruth
      ? { synthesis: new TakeMetricsAccumulator(), raw: new TakeMetricsAccumulator(), hold: new TakeMetricsAccumulator(), rest: new TakeMetricsAccumulator() }
      : null;
    this.pipeline.reset();
    for (const baseline of this.baselines) baseline.reset();
    for (const history of Object.values(this.histories)) history.reset();
    this.inputHistory.reset();
    this.lag.interrupt();
    let frames = 0;
    let scored = 0;
    // Decided by the first scored frame: a recording has truth in every frame or in none.
    let hasTruth: boolean | null = null;
    let firstScoredLine = 0;
    let lastT = 0;
    const fail = async (error: EvaluationError): Promise<never> => {
      await recording.close();
      throw error;
    };
    for await (const recorded of recording) {
      frames++;
      const line = frames + 1;
      lastT = recorded.t;
      const user = recorded.users.length > 0 ? recorded.users[0] : null;
      sensorFrameFromUser(user, this.frame);

      let started = performance.now();
      const output = this.pipeline.processFrame(this.frame, recorded.t);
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
        if (takes !== null) for (const name of METHOD_NAMES) takes[name].interrupt(recorded.t);
        continue;
      }
      const truth = user.truth;
      if (hasTruth === null) {
        if (truth === undefined && !this.settings.withoutTruth) {
          await fail(new EvaluationError('NO_TRUTH', `${file}:${line}: users[0].truth: missing; the evaluation needs ground truth in every frame (a recording from npm run simulate without --no-truth), or give --without-truth to run a take without it`));
        }
        hasTruth = truth !== undefined;
        firstScoredLine = line;
      } else if (hasTruth && truth === undefined) {
        await fail(new EvaluationError('NO_TRUTH', `${file}:${line}: users[0].truth: missing, but the frames before it have truth; a recording has truth in every frame or in none`));
      } else if (!hasTruth && truth !== undefined) {
        await fail(new EvaluationError('PARTIAL_TRUTH', `${file}:${line}: users[0].truth: present, but the first scored frame (line ${firstScoredLine}) has none; a recording has truth in every frame or in none`));
      }
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        if (truth !== undefined) for (let c = 0; c < 3; c++) this.truth[j * 3 + c] = truth.positions[j][c];
        this.candidate[j] = this.frame.confidences[j] > 0 ? 1 : 0;
        this.unusable[j] = 1 - this.candidate[j];
        this.corrupt[j] = 0;
        this.rejected[j] = this.candidate[j] === 1 && output.jointReliable[j] === 0 ? 1 : 0;
      }
      if (truth !== undefined) for (const joint of truth.corrupt) this.corrupt[joint] = 1;
      const scoredTruth = truth === undefined ? null : this.truth;
      scored++;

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
        takes.synthesis.addFrame(recorded.t, output.predictedPositions, input, this.candidate, this.rejected);
        for (const baseline of this.baselines) takes[baseline.name].addFrame(recorded.t, baseline.predicted, input, this.candidate, this.never);
        const inputJitter = this.inputHistory.push(input, this.candidate, fps);
        for (const name of METHOD_NAMES) takes[name].addInputJitter(inputJitter, this.inputHistory.lastCount);
      }
    }
    if (scored === 0) throw new EvaluationError('NO_SCORED_FRAMES', `${file}:${frames + 1}: no frame with a user to score (${frames} frames read)`);
    // A stretch still open at the end lasts until the frame that would have followed the last one.
    if (takes !== null) for (const name of METHOD_NAMES) takes[name].finish(lastT + 1000 / fps);
    return { file: basename(file), frames, methods, takes };
  }
}
