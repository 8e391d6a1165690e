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

/**
 * Two ids whose skeletons jumped onto each other's last places are taken as the sensor exchanging
 * them (two people crossing in its view): their pipelines are exchanged too when going to the
 * other's place costs less than this fraction of staying, and staying would move them more
 * than SWAP_MIN_JUMP_MM between frames together.
 */
export const SWAP_COST_RATIO = 0.5;
export const SWAP_MIN_JUMP_MM = 250;

/** One person's result for a frame. `frame` and `output` are owned by the person's pipeline and rewritten by its next frame. */
export interface PersonResult {
  readonly userId: number;
  /**
   * The person behind the id: stable while the pipeline lives, also when the sensor exchanges
   * two people's ids (the pipelines follow the people, not the ids).
   */
  readonly person: number;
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
  readonly key: number;
  readonly pipeline: SynthesisPipeline;
  readonly frame: SensorFrame;
  lastSeenT: number;
  /** [3] mean of the tracked joints in the person's last frame, mm; NaN when none. */
  readonly centre: Float64Array;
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
  private nextKey = 1;
  /** [MAX_PEOPLE × 3] this frame's tracked centre of each kept user (trackedCentre), mm. */
  private readonly centres = new Float64Array(MAX_PEOPLE * 3);
  /** Id exchanges undone so far (two pipelines given back to their people). */
  swaps = 0;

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
    const kept = nearestUsers(users, MAX_PEOPLE).filter((user, index, list) => list.findIndex((other) => other.id === user.id) === index);
    for (let u = 0; u < kept.length; u++) trackedCentre(kept[u], this.centres, u * 3);
    this.undoIdSwaps(kept);
    const results: PersonResult[] = [];
    const seen = new Set<number>();
    for (let u = 0; u < kept.length; u++) {
      const user = kept[u];
      seen.add(user.id);
      let person = this.people.get(user.id);
      if (person === undefined) {
        person = { key: this.nextKey++, pipeline: new SynthesisPipeline(this.database, this.config, this.options), frame: createSensorFrame(), lastSeenT: t, centre: new Float64Array(3).fill(Number.NaN) };
        this.people.set(user.id, person);
      }
      person.lastSeenT = t;
      person.centre.set(this.centres.subarray(u * 3, u * 3 + 3));
      sensorFrameFromUser(user, person.frame);
      results.push({ userId: user.id, person: person.key, frame: person.frame, output: person.pipeline.processFrame(person.frame, t) });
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

  /**
   * Gives the pipelines back to their people where the sensor exchanged two ids: for each pair
   * of known ids in this frame, compares how far each skeleton moved from its own last place
   * with how far it is from the other's (SWAP_COST_RATIO, SWAP_MIN_JUMP_MM).
   */
  private undoIdSwaps(users: readonly RecordedUser[]): void {
    const now = this.centres;
    for (let a = 0; a < users.length; a++) {
      for (let b = a + 1; b < users.length; b++) {
        const pa = this.people.get(users[a].id);
        const pb = this.people.get(users[b].id);
        if (pa === undefined || pb === undefined || Number.isNaN(now[a * 3]) || Number.isNaN(now[b * 3]) || Number.isNaN(pa.centre[0]) || Number.isNaN(pb.centre[0])) continue;
        const stay = distance(now, a * 3, pa.centre) + distance(now, b * 3, pb.centre);
        const exchange = distance(now, a * 3, pb.centre) + distance(now, b * 3, pa.centre);
        if (stay > SWAP_MIN_JUMP_MM && exchange < SWAP_COST_RATIO * stay) {
          this.people.set(users[a].id, pb);
          this.people.set(users[b].id, pa);
          this.swaps++;
        }
      }
    }
  }
}

/** Writes the mean of a user's tracked joints (pc > 0), mm, into out[offset..offset+2] (NaN when none). */
function trackedCentre(user: RecordedUser, out: Float64Array, offset: number): void {
  let count = 0;
  out.fill(0, offset, offset + 3);
  if (user.state === 'tracked') {
    for (const joint of user.joints) {
      if (joint === null || joint[3] <= 0) continue;
      out[offset] += joint[0];
      out[offset + 1] += joint[1];
      out[offset + 2] += joint[2];
      count++;
    }
  }
  if (count === 0) out.fill(Number.NaN, offset, offset + 3);
  else for (let c = 0; c < 3; c++) out[offset + c] /= count;
}

/** Distance between a[offset..offset+2] and b[0..2]. */
function distance(a: Float64Array, offset: number, b: Float64Array): number {
  return Math.hypot(a[offset] - b[0], a[offset + 1] - b[1], a[offset + 2] - b[2]);
}
