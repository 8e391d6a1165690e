import type { RecordedFrame, RecordingHeader } from '../../src/recording/recordingTypes';
import { CodedError } from '../../src/errors/CodedError';

/**
 * A skeleton source: the live sensor, a replayed recording, or frames piped on stdin.
 * Hardware stays behind this interface so tests and demos need no sensor.
 *
 * Frames are emitted in sensor space (skeleton-recording v1) through `onFrame`; a source
 * never throws from its emitting path: faults go to `onError` with a stable code.
 */
export interface SkeletonSourceEvents {
  onFrame(frame: RecordedFrame): void;
  onError(error: SourceError): void;
  /** The source has no more frames (end of a non-looping replay, stdin closed). */
  onEnd(): void;
}

export interface SkeletonSource {
  /** Describes the stream (fps, source text) for the recorder and for viewers' hello. */
  readonly header: RecordingHeader;
  /** Starts emitting frames. Rejects with a SourceError when the source cannot start. */
  start(events: SkeletonSourceEvents): Promise<void>;
  /** Stops emitting and releases the device or file. Safe to call twice. */
  stop(): Promise<void>;
}

export type SourceErrorCode =
  | 'SOURCE_NOT_FOUND'
  | 'SOURCE_INVALID'
  | 'SOURCE_FAILED'
  | 'NITE_LIBRARY_MISSING'
  | 'NITE_INIT_FAILED'
  | 'NITE_LAYOUT_UNKNOWN';

export class SourceError extends CodedError<SourceErrorCode> {
  constructor(code: SourceErrorCode, message: string) {
    super('SourceError', code, message);
  }
}
