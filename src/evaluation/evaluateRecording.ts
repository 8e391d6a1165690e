import { basename } from 'node:path';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { openRecording } from '../recording/readRecordingFile';
import { SynthesisPipeline, type PipelineOptions } from '../synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../synthesis/sensorFrame';
import type { BaselineMethod } from './BaselineMethod';
import { EvaluationError } from './EvaluationError';
import { HoldBaseline } from './holdBaseline';
import { JitterHistory } from './JitterHistory';
import { MetricsAccumulator } from './MetricsAccumulator';
import { RawBaseline } from './rawBaseline';
import { RestBaseline } from './restBaseline';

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

  constructor(database: SegmentDatabase, options: Partial<PipelineOptions> = {}) {
    this.pipeline = new SynthesisPipeline(database, {}, options);
  }

  /**
   * Runs one recording through every method, frame by frame in time order (the pipeline never
   * sees truth), and scores against truth. Rejects with RecordingError for a bad file and with
   * EvaluationError (NO_TRUTH, NO_SCORED_FRAMES) for one that cannot be scored.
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
    this.pipeline.reset();
    for (const baseline of this.baselines) baseline.reset();
    for (const history of Object.values(this.histories)) history.reset();
    let frames = 0;
    let scored = 0;
    for await (const recorded of recording) {
      frames++;
      const line = frames + 1;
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
        continue;
      }
      const truth = user.truth;
      if (truth === undefined) {
        await recording.close();
        throw new EvaluationError('NO_TRUTH', `${file}:${line}: users[0].truth: missing; the evaluation needs ground truth in every frame (a recording from npm run simulate without --no-truth)`);
      }
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        for (let c = 0; c < 3; c++) this.truth[j * 3 + c] = truth.positions[j][c];
        this.candidate[j] = this.frame.confidences[j] > 0 ? 1 : 0;
        this.unusable[j] = 1 - this.candidate[j];
        this.corrupt[j] = 0;
        this.rejected[j] = this.candidate[j] === 1 && output.jointReliable[j] === 0 ? 1 : 0;
      }
      for (const joint of truth.corrupt) this.corrupt[joint] = 1;
      scored++;

      methods.synthesis.addFrame(output.predictedPositions, this.truth, this.unusable, this.corrupt, this.candidate, this.rejected);
      for (const baseline of this.baselines) methods[baseline.name].addFrame(baseline.predicted, this.truth, this.unusable, this.corrupt, this.candidate, this.never);

      const truthJitter = this.histories.truth.push(this.truth, fps);
      const synthesisJitter = this.histories.synthesis.push(output.predictedPositions, fps);
      if (truthJitter >= 0) methods.synthesis.addJitter(synthesisJitter, truthJitter);
      for (const baseline of this.baselines) {
        const jitter = this.histories[baseline.name].push(baseline.predicted, fps);
        if (truthJitter >= 0) methods[baseline.name].addJitter(jitter, truthJitter);
      }
    }
    if (scored === 0) throw new EvaluationError('NO_SCORED_FRAMES', `${file}:${frames + 1}: no frame with a user to score (${frames} frames read)`);
    return { file: basename(file), frames, methods };
  }
}
