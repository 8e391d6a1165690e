import { basename } from 'node:path';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { openRecording } from '../recording/readRecordingFile';
import type { RecordedUser } from '../recording/recordingTypes';
import type { SynthesisPipeline, PipelineOptions } from '../synthesis/SynthesisPipeline';
import { EvaluationError } from './EvaluationError';
import type { LagAccumulator } from './LagAccumulator';
import type { MethodName } from './methodNames';
import type { MetricsAccumulator } from './MetricsAccumulator';
import type { TakeMetricsAccumulator } from './TakeMetricsAccumulator';
import { UserScorer, type UserScores } from './UserScorer';
import { selectedUserIndex, type UserSelection } from './userSelection';

export { METHOD_NAMES, type MethodName } from './methodNames';

/** The scores of one recording. */
export interface RecordingResult {
  /** File name without its folder, as the report shows it. */
  readonly file: string;
  /** Frames read (every frame line). */
  readonly frames: number;
  /** The selected user's scores (the first user of each frame unless `--user ID`). */
  readonly methods: Record<MethodName, MetricsAccumulator>;
  /** The metrics that need no truth (`--without-truth` runs only; null otherwise). */
  readonly takes: Record<MethodName, TakeMetricsAccumulator> | null;
  /** `--user all`: every user id of the recording scored on its own, ascending by id; null otherwise. */
  readonly users: ReadonlyMap<number, UserScores> | null;
}

/** How a run treats recordings. */
export interface EvaluationSettings {
  /**
   * Accept recordings without truth (../shared/spec/evaluation.md, `--without-truth`): they are
   * run the same way with every truth-based field null, and every method of every recording
   * gets the TakeMetrics fields.
   */
  readonly withoutTruth: boolean;
  /** Which user of each frame to score (default 'first', the contract's). */
  readonly user?: UserSelection;
}

/**
 * Everything one evaluation run reuses from recording to recording: the selected user's scorer
 * with its pipeline (reset between recordings: each recording is a new person) and baselines.
 * With `--user all` every user id of a recording also gets a scorer of its own, created for that
 * recording, so no state passes between people or recordings.
 */
export class EvaluationRun {
  readonly pipeline: SynthesisPipeline;
  /** Wall time (ms) of the reliability stage of every frame evaluated so far, for the selected user. */
  readonly reliabilityTimes: number[];
  /** The synthesis's lag behind the truth, over every recording of the run (selected user, reliable joints only). */
  readonly lag: LagAccumulator;
  private readonly selected: UserScorer;
  private readonly selection: UserSelection;

  constructor(
    private readonly database: SegmentDatabase,
    private readonly options: Partial<PipelineOptions> = {},
    private readonly settings: EvaluationSettings = { withoutTruth: false },
  ) {
    this.selection = settings.user ?? 'first';
    this.selected = new UserScorer(database, options, settings);
    this.pipeline = this.selected.pipeline;
    this.reliabilityTimes = this.selected.reliabilityTimes;
    this.lag = this.selected.lag;
  }

  /**
   * Runs one recording through every method, frame by frame in time order (the pipeline never
   * sees truth), and scores against truth. Rejects with RecordingError for a bad file and with
   * EvaluationError for one that cannot be scored: NO_TRUTH (a frame without truth, unless the
   * run accepts recordings without truth), PARTIAL_TRUTH (truth in some frames only),
   * NO_SCORED_FRAMES, NO_SUCH_USER (`--user ID` and no frame has that id).
   */
  async evaluate(file: string): Promise<RecordingResult> {
    const recording = await openRecording(file);
    const fps = recording.header.fps;
    this.selected.begin(fps);
    const perUser = this.selection === 'all' ? new Map<number, UserScorer>() : null;
    // Times of the frames so far, so that a user who appears late is given the frames before as empty ones.
    const times: number[] = [];
    const seenIds = new Set<number>();
    let frames = 0;
    let lastT = 0;
    for await (const recorded of recording) {
      frames++;
      const line = frames + 1;
      lastT = recorded.t;
      for (const user of recorded.users) seenIds.add(user.id);
      const index = selectedUserIndex(recorded.users, this.selection);
      try {
        this.selected.addFrame(recorded.t, index < 0 ? null : recorded.users[index], { file, line, index });
        if (perUser !== null) this.addToEveryUser(perUser, recorded.users, recorded.t, times, fps, file, line);
      } catch (error) {
        await recording.close();
        throw error;
      }
      if (perUser !== null) times.push(recorded.t);
    }
    const scores = this.selected.finish(lastT);
    if (typeof this.selection === 'number' && !seenIds.has(this.selection)) {
      const present = seenIds.size === 0 ? 'none' : [...seenIds].sort((a, b) => a - b).join(', ');
      throw new EvaluationError('NO_SUCH_USER', `${file}: --user ${this.selection}: no user with id ${this.selection} in any of its ${frames} frames (ids present: ${present}); give --user with one of them, or --user all`);
    }
    if (scores.scoredFrames === 0) throw new EvaluationError('NO_SCORED_FRAMES', `${file}:${frames + 1}: no frame with a user to score (${frames} frames read)`);
    let users: Map<number, UserScores> | null = null;
    if (perUser !== null) {
      users = new Map();
      for (const id of [...perUser.keys()].sort((a, b) => a - b)) users.set(id, perUser.get(id)!.finish(lastT));
    }
    return { file: basename(file), frames, methods: scores.methods, takes: scores.takes, users };
  }

  /**
   * `--user all`: one frame for every user id met so far. A new id gets a fresh scorer that is
   * first given the earlier frames as frames without that user, so each id is scored exactly as
   * a recording of that person alone (the same frames, the others removed) would be.
   */
  private addToEveryUser(perUser: Map<number, UserScorer>, users: readonly RecordedUser[], t: number, times: readonly number[], fps: number, file: string, line: number): void {
    users.forEach((user, index) => {
      let scorer = perUser.get(user.id);
      if (scorer === undefined) {
        const fresh = new UserScorer(this.database, this.options, this.settings);
        fresh.begin(fps);
        times.forEach((earlier, k) => fresh.addFrame(earlier, null, { file, line: k + 2, index: -1 }));
        perUser.set(user.id, fresh);
        scorer = fresh;
      }
      scorer.addFrame(t, user, { file, line, index });
    });
    for (const [id, scorer] of perUser) if (!users.some((user) => user.id === id)) scorer.addFrame(t, null, { file, line, index: -1 });
  }
}
