import { readSegmentDatabase } from '../database/readSegmentDatabase';
import { SegmentDatabaseError } from '../database/SegmentDatabaseError';
import { SynthesisPipeline } from '../synthesis/SynthesisPipeline';
import { createSensorFrame, sensorFrameFromUser } from '../synthesis/sensorFrame';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { PoseMessage, SynthesisConfig, WorkerErrorCode, WorkerReply, WorkerRequest } from './messages';

/** Posts a reply with an optional transfer list (the worker's postMessage, or a test's). */
export type PostReply = (reply: WorkerReply, transfer?: Transferable[]) => void;

const CONFIG_KEYS: readonly (keyof SynthesisConfig)[] = ['privacy', 'k', 'halfLife'];

/**
 * The synthesis worker's message loop, without the worker: it owns the database and the
 * pipeline (reliability + synthesis) and answers every request with `ready`, `pose`,
 * `disposed` or `error` (stable code, message saying what and what to do). Nothing is
 * swallowed: a frame that fails gives an error reply and the worker keeps serving.
 * Unknown message types are answered with BAD_MESSAGE (and logged, as DRACOLoader does).
 */
export class SynthesisWorkerHandler {
  private pipeline: SynthesisPipeline | null = null;
  private readonly frame = createSensorFrame();
  private readonly post: PostReply;

  constructor(post: PostReply) {
    this.post = post;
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
          this.init(id, request.database, request.config);
          break;
        case 'frame':
          this.processFrame(request);
          break;
        case 'config':
          this.configure(id, request.config);
          break;
        case 'dispose':
          this.pipeline = null;
          this.post({ type: 'disposed', id });
          break;
        default:
          console.warn(`synthesis worker: unknown message type ${JSON.stringify((request as { type: string }).type)}`);
          this.error(id, 'BAD_MESSAGE', `unknown message type ${JSON.stringify((request as { type: string }).type)}; expected init, frame, config or dispose`);
      }
    } catch (error) {
      const known = error instanceof SegmentDatabaseError || error instanceof RangeError;
      this.error(id, error instanceof SegmentDatabaseError ? 'BAD_DATABASE' : known ? 'BAD_MESSAGE' : 'INTERNAL', (error as Error).message);
    }
  }

  private init(id: number, database: unknown, config: Partial<SynthesisConfig> | undefined): void {
    if (!(database instanceof ArrayBuffer)) {
      this.error(id, 'BAD_DATABASE', 'init needs the segment database as an ArrayBuffer (fetch public/segments.bin and transfer it)');
      return;
    }
    const segments = readSegmentDatabase(database);
    const checked = config === undefined ? {} : this.checkConfig(id, config);
    if (checked === null) return;
    this.pipeline = new SynthesisPipeline(segments, checked);
    this.post({ type: 'ready', id, frames: segments.frames, segments: segments.segments });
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
      this.error(id, 'BAD_MESSAGE', 'config must be an object like {privacy: true, k: 10, halfLife: 0.1}');
      return null;
    }
    const out: Partial<SynthesisConfig> = {};
    for (const [key, value] of Object.entries(config)) {
      if (!CONFIG_KEYS.includes(key as keyof SynthesisConfig)) {
        this.error(id, 'BAD_MESSAGE', `unknown config key ${JSON.stringify(key)}; known keys: ${CONFIG_KEYS.join(', ')}`);
        return null;
      }
      if (key === 'privacy' && typeof value !== 'boolean') return this.badValue(id, key, 'true or false');
      if (key === 'k' && !(Number.isInteger(value) && (value as number) >= 1 && (value as number) <= 64)) return this.badValue(id, key, 'a whole number from 1 to 64');
      if (key === 'halfLife' && !(typeof value === 'number' && value > 0 && value <= 2)) return this.badValue(id, key, 'seconds in (0, 2]');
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
    const user = request.user;
    if (user !== null && (typeof user !== 'object' || !Array.isArray(user.joints) || user.joints.length !== SENSOR_JOINT_COUNT)) {
      this.error(id, 'BAD_FRAME', `frame ${id}: user.joints must be an array of ${SENSOR_JOINT_COUNT} entries (null or 9 numbers)`);
      return;
    }
    if (user) {
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const joint = user.joints[j];
        if (joint !== null && !(Array.isArray(joint) && joint.length === 9 && joint.every((v) => typeof v === 'number' && Number.isFinite(v)))) {
          this.error(id, 'BAD_FRAME', `frame ${id}: user.joints[${j}] must be null or 9 finite numbers`);
          return;
        }
      }
    }
    if (typeof request.t !== 'number' || !Number.isFinite(request.t)) {
      this.error(id, 'BAD_FRAME', `frame ${id}: t must be a finite number of milliseconds`);
      return;
    }
    const started = performance.now();
    sensorFrameFromUser(user, this.frame);
    const output = this.pipeline.processFrame(this.frame, request.t);
    // Fresh buffers per reply: they are transferred to the main thread.
    const sensorPositions = new Float32Array(SENSOR_JOINT_COUNT * 3);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const present = this.frame.confidences[j] >= 0;
      for (let c = 0; c < 3; c++) sensorPositions[j * 3 + c] = present ? this.frame.positions[j * 3 + c] : Number.NaN;
    }
    const reply: PoseMessage = {
      type: 'pose',
      id,
      t: request.t,
      receivedAt: request.receivedAt,
      sentAt: request.sentAt,
      rootPosition: Float32Array.from(output.rootPosition),
      rotations: new Float32Array(output.rotations.subarray(0, BONE_COUNT * 4)),
      boneSource: Uint8Array.from(output.boneSource),
      sensorPositions,
      jointReliable: Uint8Array.from(output.jointReliable),
      segment: output.segment,
      workerMs: performance.now() - started,
    };
    this.post(reply, [reply.rootPosition.buffer, reply.rotations.buffer, reply.boneSource.buffer, reply.sensorPositions.buffer, reply.jointReliable.buffer]);
  }

  private error(id: number, code: WorkerErrorCode, message: string): void {
    this.post({ type: 'error', id, code, message });
  }
}
