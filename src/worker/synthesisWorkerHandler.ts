import { readSegmentDatabase } from '../database/readSegmentDatabase';
import { SegmentDatabaseError } from '../database/SegmentDatabaseError';
import { PeopleSynthesis } from '../synthesis/PeopleSynthesis';
import { PipelineWarmUp } from '../synthesis/pipelineWarmUp';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { DatabaseDownloadError, downloadSegmentDatabase } from './downloadSegmentDatabase';
import type { PersonPose, PoseMessage, WorkerErrorCode, WorkerReply, WorkerRequest } from './messages';
import { DEFAULT_SYNTHESIS_CONFIG, isValidConfigValue, SYNTHESIS_CONFIG_RANGES, type SynthesisConfig } from '../synthesis/synthesisConfig';

/** Posts a reply with an optional transfer list (the worker's postMessage, or a test's). */
export type PostReply = (reply: WorkerReply, transfer?: Transferable[]) => void;

/** Downloads segments.bin for an init with `databaseUrl` (downloadSegmentDatabase, or a test's). */
export type DownloadDatabase = (url: string) => Promise<ArrayBuffer>;

/** Runs a function soon, after messages already queued (setTimeout 0, or a test's). */
export type Schedule = (run: () => void) => void;

const CONFIG_KEYS = Object.keys(SYNTHESIS_CONFIG_RANGES) as readonly (keyof SynthesisConfig)[];

/**
 * The synthesis worker's message loop, without the worker: it owns the database and a
 * pipeline per person (PeopleSynthesis: reliability + synthesis) and answers every request
 * with `loading`, `ready`, `pose`, `disposed` or `error` (stable code, message saying what
 * and what to do). Nothing is
 * swallowed: a frame that fails gives an error reply and the worker keeps serving.
 * Unknown message types are answered with BAD_MESSAGE (and logged, as DRACOLoader does).
 * An init with `databaseUrl` downloads the database first and answers when it is read; a
 * later init or a dispose makes the answer to an earlier download moot (it is dropped).
 */
export class SynthesisWorkerHandler {
  private pipeline: PeopleSynthesis | null = null;
  private readonly post: PostReply;
  private readonly download: DownloadDatabase;
  /** Counts init and dispose requests, so a download that finishes late knows it is stale. */
  private generation = 0;
  private readonly schedule: Schedule;
  /** The warm-up running until the first frame (pipelineWarmUp.ts), or null. */
  private warmUp: PipelineWarmUp | null = null;
  private warmUpRun = 0;

  constructor(post: PostReply, download: DownloadDatabase = downloadSegmentDatabase, schedule: Schedule = (run) => void setTimeout(run, 0)) {
    this.post = post;
    this.download = download;
    this.schedule = schedule;
  }

  /** Frames the warm-up has run (for tests). */
  get warmUpFrames(): number {
    return this.warmUpRun;
  }

  /** Warms the pipeline's code up in steps, between messages, until the first real frame. */
  private startWarmUp(warmUp: PipelineWarmUp): void {
    this.warmUp = warmUp;
    const step = (): void => {
      if (this.warmUp !== warmUp) return;
      const more = warmUp.run();
      this.warmUpRun = warmUp.framesRun;
      if (more) this.schedule(step);
      else this.warmUp = null;
    };
    this.schedule(step);
  }

  handle(message: unknown): void {
    const request = message as WorkerRequest;
    const id = typeof request?.id === 'number' ? request.id : -1;
    if (!request || typeof request !== 'object' || typeof request.type !== 'string' || id < 0) {
      this.error(id, 'BAD_MESSAGE', 'worker messages are objects {type, id} with a string type and a numeric id');
      return;
    }
    try {
      switch (request.type) {
        case 'init':
          this.generation++;
          if (request.databaseUrl !== undefined && request.database === undefined) this.initFromUrl(id, request.databaseUrl, request.config);
          else this.init(id, request.database, request.config);
          break;
        case 'frame':
          this.processFrame(request);
          break;
        case 'config':
          this.configure(id, request.config);
          break;
        case 'dispose':
          this.generation++;
          this.pipeline = null;
          this.warmUp = null;
          this.post({ type: 'disposed', id });
          break;
        default:
          console.warn(`synthesis worker: unknown message type ${JSON.stringify((request as { type: string }).type)}`);
          this.error(id, 'BAD_MESSAGE', `unknown message type ${JSON.stringify((request as { type: string }).type)}; expected init, frame, config or dispose`);
      }
    } catch (error) {
      this.fail(id, error);
    }
  }

  private initFromUrl(id: number, url: unknown, config: Partial<SynthesisConfig> | undefined): void {
    if (typeof url !== 'string') {
      this.error(id, 'BAD_MESSAGE', 'init.databaseUrl must be the URL of segments.bin as a string');
      return;
    }
    const generation = this.generation;
    this.post({ type: 'loading', id });
    this.download(url)
      .then((database) => {
        if (generation === this.generation) this.init(id, database, config);
      })
      .catch((error: unknown) => {
        if (generation === this.generation) this.fail(id, error);
      });
  }

  private init(id: number, database: unknown, config: Partial<SynthesisConfig> | undefined): void {
    if (!(database instanceof ArrayBuffer)) {
      this.error(id, 'BAD_DATABASE', 'init needs the segment database: an ArrayBuffer (public/segments.bin, transferred) or databaseUrl');
      return;
    }
    const segments = readSegmentDatabase(database);
    const checked = config === undefined ? {} : this.checkConfig(id, config);
    if (checked === null) return;
    this.pipeline = new PeopleSynthesis(segments, checked);
    this.post({ type: 'ready', id, frames: segments.frames, segments: segments.segments });
    this.startWarmUp(new PipelineWarmUp(segments));
  }

  private configure(id: number, config: unknown): void {
    if (!this.pipeline) {
      this.error(id, 'NOT_READY', 'config before init: send init with the segment database first');
      return;
    }
    const checked = this.checkConfig(id, config);
    if (checked === null) return;
    this.pipeline.configure(checked);
  }

  /** Validates a config object; posts BAD_MESSAGE and returns null when it is not one. */
  private checkConfig(id: number, config: unknown): Partial<SynthesisConfig> | null {
    if (!config || typeof config !== 'object') {
      this.error(id, 'BAD_MESSAGE', `config must be an object like ${JSON.stringify(DEFAULT_SYNTHESIS_CONFIG)}`);
      return null;
    }
    const out: Partial<SynthesisConfig> = {};
    for (const [key, value] of Object.entries(config)) {
      if (!CONFIG_KEYS.includes(key as keyof SynthesisConfig)) {
        this.error(id, 'BAD_MESSAGE', `unknown config key ${JSON.stringify(key)}; known keys: ${CONFIG_KEYS.join(', ')}`);
        return null;
      }
      if (!isValidConfigValue(key as keyof SynthesisConfig, value)) return this.badValue(id, key, SYNTHESIS_CONFIG_RANGES[key as keyof SynthesisConfig]);
      (out as Record<string, unknown>)[key] = value;
    }
    return out;
  }

  private badValue(id: number, key: string, expected: string): null {
    this.error(id, 'BAD_MESSAGE', `config.${key} must be ${expected}`);
    return null;
  }

  private processFrame(request: Extract<WorkerRequest, { type: 'frame' }>): void {
    const id = request.id;
    if (!this.pipeline) {
      this.error(id, 'NOT_READY', 'frame before init: send init with the segment database first');
      return;
    }
    const users = request.users;
    if (!Array.isArray(users)) {
      this.error(id, 'BAD_FRAME', `frame ${id}: users must be an array of users ({id, state, joints}), empty when the frame has none`);
      return;
    }
    for (let u = 0; u < users.length; u++) {
      const problem = userProblem(users[u]);
      if (problem !== null) {
        this.error(id, 'BAD_FRAME', `frame ${id}: users[${u}]${problem}`);
        return;
      }
    }
    if (typeof request.t !== 'number' || !Number.isFinite(request.t)) {
      this.error(id, 'BAD_FRAME', `frame ${id}: t must be a finite number of milliseconds`);
      return;
    }
    // Real work has come: the warm-up stops.
    this.warmUp = null;
    const started = performance.now();
    const result = this.pipeline.processFrame(users, request.t);
    const transfer: Transferable[] = [];
    const people = result.people.map(({ userId, person, frame, output }): PersonPose => {
      // Fresh buffers per reply: they are transferred to the main thread.
      const sensorPositions = new Float32Array(SENSOR_JOINT_COUNT * 3);
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const present = frame.confidences[j] >= 0;
        for (let c = 0; c < 3; c++) sensorPositions[j * 3 + c] = present ? frame.positions[j * 3 + c] : Number.NaN;
      }
      const pose: PersonPose = {
        userId,
        person,
        rootPosition: Float32Array.from(output.rootPosition),
        rotations: new Float32Array(output.rotations.subarray(0, BONE_COUNT * 4)),
        boneSource: Uint8Array.from(output.boneSource),
        sensorPositions,
        jointReliable: Uint8Array.from(output.jointReliable),
        segment: output.segment,
      };
      transfer.push(pose.rootPosition.buffer, pose.rotations.buffer, pose.boneSource.buffer, pose.sensorPositions.buffer, pose.jointReliable.buffer);
      return pose;
    });
    const reply: PoseMessage = { type: 'pose', id, t: request.t, receivedAt: request.receivedAt, sentAt: request.sentAt, people, truncated: result.truncated, workerMs: performance.now() - started };
    this.post(reply, transfer);
  }

  /** Answers a request that threw: the error's stable code where it has one, else INTERNAL. */
  private fail(id: number, error: unknown): void {
    const message = error instanceof Error ? error.message : String(error);
    if (error instanceof SegmentDatabaseError) this.error(id, 'BAD_DATABASE', message);
    else if (error instanceof DatabaseDownloadError) this.error(id, error.code, message);
    else if (error instanceof RangeError) this.error(id, 'BAD_MESSAGE', message);
    else this.error(id, 'INTERNAL', message);
  }

  private error(id: number, code: WorkerErrorCode, message: string): void {
    this.post({ type: 'error', id, code, message });
  }
}

/** What is wrong with one user of a frame message (" .field: …"), or null when it is a user. */
function userProblem(user: unknown): string | null {
  if (!user || typeof user !== 'object') return ' must be a user object {id, state, joints}';
  const { id, state, joints } = user as { id: unknown; state: unknown; joints: unknown };
  if (typeof id !== 'number' || !Number.isInteger(id) || id <= 0) return '.id must be a positive whole number';
  if (state !== 'tracked' && state !== 'calibrating' && state !== 'lost') return '.state must be "tracked", "calibrating" or "lost"';
  if (!Array.isArray(joints) || joints.length !== SENSOR_JOINT_COUNT) return `.joints must be an array of ${SENSOR_JOINT_COUNT} entries (null or 9 numbers)`;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const joint: unknown = joints[j];
    if (joint !== null && !(Array.isArray(joint) && joint.length === 9 && joint.every((v) => typeof v === 'number' && Number.isFinite(v)))) return `.joints[${j}] must be null or 9 finite numbers`;
  }
  return null;
}
