import type { SegmentDatabase } from '../database/SegmentDatabase';
import type { RecordedUser } from '../recording/recordingTypes';
import { nearestUsers } from '../recording/selectUsers';
import { createSensorFrame, sensorFrameFromUser, type SensorFrame } from './sensorFrame';
import type { SynthesisConfig } from './synthesisConfig';
import { type PipelineOptions, type PipelineOutput, SynthesisPipeline } from './SynthesisPipeline';

/** Most people synthesized at once; a frame with more keeps the nearest (nearestUsers). */
export const MAX_PEOPLE = 6;
/**
 * A person's pipeline is forgotten when their id has been missing from the frames this long
 * (sensor time, ms): NiTE2 keeps an id while it tracks the person and gives a returning person
 * a new one, so a missing id that comes back within this time is the same person after a
 * dropped frame or two, and one that does not is gone.
 */
export const FORGET_AFTER_MS = 3000;

/** One person's result for a frame. `frame` and `output` are owned by the person's pipeline and rewritten by its next frame. */
export interface PersonResult {
  readonly userId: number;
  /** The sensor frame the pipeline was given (the user's joints, flat). */
  readonly frame: SensorFrame;
  readonly output: PipelineOutput;
}

/** What one frame gave: a result per person in the frame (frame order), and how many users were left out. */
export interface PeopleFrameResult {
  readonly people: readonly PersonResult[];
  /** Users of the frame beyond MAX_PEOPLE, left out (the farthest ones). */
  readonly truncated: number;
}

interface Person {
  readonly pipeline: SynthesisPipeline;
  readonly frame: SensorFrame;
  lastSeenT: number;
}

/**
 * A SynthesisPipeline per tracked person (per user id): created when an id first appears, with
 * its own reliability state, proportions, floor and segment history, and dropped once the id has
 * been missing for FORGET_AFTER_MS; a person who returns under a new id starts fresh. The
 * pipelines share only the (read-only) segment database and the config, so nothing one person
 * does changes another's output.
 */
export class PeopleSynthesis {
  private readonly database: SegmentDatabase;
  private readonly options: Partial<PipelineOptions>;
  private config: Partial<SynthesisConfig>;
  private readonly people = new Map<number, Person>();

  constructor(database: SegmentDatabase, config: Partial<SynthesisConfig> = {}, options: Partial<PipelineOptions> = {}) {
    this.database = database;
    this.config = { ...config };
    this.options = options;
  }

  /** Ids with a pipeline now, in the order they appeared. */
  get userIds(): number[] {
    return [...this.people.keys()];
  }

  /** The pipeline of a user id, or undefined. */
  pipelineOf(userId: number): SynthesisPipeline | undefined {
    return this.people.get(userId)?.pipeline;
  }

  /** Changes privacy / K / half-life for every person, now and later. Throws RangeError for bad values (then nothing changes). */
  configure(config: Partial<SynthesisConfig>): void {
    const pipelines = [...this.people.values()].map((person) => person.pipeline);
    // The first pipeline validates; the rest cannot fail on what it accepted.
    if (pipelines.length > 0) pipelines[0].configure(config);
    for (const pipeline of pipelines.slice(1)) pipeline.configure(config);
    this.config = { ...this.config, ...config };
  }

  /**
   * One sensor frame at time t (ms): every user of the frame (the nearest MAX_PEOPLE) through
   * their own pipeline, in the frame's order; ids missing for FORGET_AFTER_MS are forgotten.
   * A user whose id is given twice in one frame is synthesized once (the first entry).
   */
  processFrame(users: readonly RecordedUser[], t: number): PeopleFrameResult {
    const kept = nearestUsers(users, MAX_PEOPLE);
    const results: PersonResult[] = [];
    const seen = new Set<number>();
    for (const user of kept) {
      if (seen.has(user.id)) continue;
      seen.add(user.id);
      let person = this.people.get(user.id);
      if (person === undefined) {
        person = { pipeline: new SynthesisPipeline(this.database, this.config, this.options), frame: createSensorFrame(), lastSeenT: t };
        this.people.set(user.id, person);
      }
      person.lastSeenT = t;
      sensorFrameFromUser(user, person.frame);
      results.push({ userId: user.id, frame: person.frame, output: person.pipeline.processFrame(person.frame, t) });
    }
    for (const [id, person] of this.people) {
      // |Δt| also forgets people when time goes back (a replay that starts over).
      if (!seen.has(id) && Math.abs(t - person.lastSeenT) > FORGET_AFTER_MS) this.people.delete(id);
    }
    return { people: results, truncated: users.length - kept.length };
  }

  /** Forgets everyone. */
  reset(): void {
    this.people.clear();
  }
}
