import type { SynthesisConfig } from '../synthesis/synthesisConfig';
import type { RecordedUser } from '../recording/recordingTypes';

/**
 * Messages between the main thread and the synthesis worker. Every message is `{type, id}`;
 * `id` pairs a reply with its request (frames reuse the id of the frame they answer).
 * Big buffers travel in transfer lists; errors always come back as `{type: 'error'}`.
 *
 * Main → worker:
 *   init     the segment database (an ArrayBuffer transferred once, or the URL the worker
 *            downloads it from itself) and the initial config
 *   frame    one sensor frame: its users (every tracked person; a pipeline each, MAX_PEOPLE at most)
 *   config   privacy / K / half-life changes
 *   dispose  release everything; the worker answers 'disposed' and can then be terminated
 * Worker → main:
 *   loading  an init with databaseUrl was received and the download has started
 *   ready    the database was read; its size
 *   pose     the synthesized canonical pose of every person in one frame
 *   error    something failed; `code` is stable (see WorkerErrorCode), `message` says what and what to do
 */

/**
 * Exactly one of `database` and `databaseUrl`. With the URL the worker downloads the database
 * itself, so the download and the parse never wait for a busy main thread (creating the scene
 * holds it for seconds with a software renderer).
 */
export interface InitMessage {
  type: 'init';
  id: number;
  database?: ArrayBuffer;
  /** Absolute URL of segments.bin. */
  databaseUrl?: string;
  config?: Partial<SynthesisConfig>;
}

export interface FrameMessage {
  type: 'frame';
  id: number;
  /** Sensor timestamp of the frame, ms (recording `t`). */
  t: number;
  /** The frame's users (recording `users`): every person gets a pipeline of their own. */
  users: RecordedUser[];
  /** performance.now() on the main thread when the frame arrived, for latency measurement. */
  receivedAt: number;
  /** Bridge wall-clock send time (Date.now() ms) if the wire message carried it. */
  sentAt?: number;
}

export interface ConfigMessage {
  type: 'config';
  id: number;
  config: Partial<SynthesisConfig>;
}

export interface DisposeMessage {
  type: 'dispose';
  id: number;
}

export type WorkerRequest = InitMessage | FrameMessage | ConfigMessage | DisposeMessage;

export interface LoadingMessage {
  type: 'loading';
  id: number;
}

export interface ReadyMessage {
  type: 'ready';
  id: number;
  frames: number;
  segments: number;
}

/** One person's synthesized pose in a PoseMessage. */
export interface PersonPose {
  /** The sensor's user id. */
  userId: number;
  /** The person behind it, stable while tracked, also when the sensor exchanges two ids (PeopleSynthesis). */
  person: number;
  /** [3] canonical root (hips) position, metres. */
  rootPosition: Float32Array;
  /** [B×4] canonical local rotations, x,y,z,w (CANONICAL_BONES order). */
  rotations: Float32Array;
  /** [B] per bone: SOURCE_SENSOR, SOURCE_REPLACED or SOURCE_NEVER_SENSED. */
  boneSource: Uint8Array;
  /** [15×3] the sensor joints as received, mm, sensor space (NaN when null). */
  sensorPositions: Float32Array;
  /** [15] per sensor joint: 1 reliable and used, 0 unreliable or missing. */
  jointReliable: Uint8Array;
  /** Index of the segment that fills the unreliable bones, or -1. */
  segment: number;
}

export interface PoseMessage {
  type: 'pose';
  id: number;
  t: number;
  receivedAt: number;
  sentAt?: number;
  /** Every person of the frame (the nearest MAX_PEOPLE), in the frame's order; empty when it had none. */
  people: PersonPose[];
  /** Users of the frame left out because it had more than MAX_PEOPLE (the farthest). */
  truncated: number;
  /** Worker time spent on this frame, all people together, ms. */
  workerMs: number;
}

/**
 * NOT_READY: frame or config before the database is read. BAD_DATABASE: the database is
 * corrupt or not a database. DATABASE_UNAVAILABLE: its download failed. BAD_MESSAGE, BAD_FRAME:
 * a malformed request. INTERNAL: a bug.
 */
export type WorkerErrorCode = 'NOT_READY' | 'BAD_MESSAGE' | 'BAD_DATABASE' | 'DATABASE_UNAVAILABLE' | 'BAD_FRAME' | 'INTERNAL';

export interface ErrorMessage {
  type: 'error';
  id: number;
  code: WorkerErrorCode;
  message: string;
}

export interface DisposedMessage {
  type: 'disposed';
  id: number;
}

export type WorkerReply = LoadingMessage | ReadyMessage | PoseMessage | ErrorMessage | DisposedMessage;
