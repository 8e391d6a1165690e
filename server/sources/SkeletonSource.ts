import type { RecordedFrame, RecordingHeader } from '../../src/recording/recordingTypes';
import { RecordingError } from '../../src/recording/RecordingError';
import { CodedError } from '../../src/errors/CodedError';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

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

/** The recording header of a source: skeleton-recording v1, mm, the 15 NiTE2 joints, `fps` and the free-text `source`. */
export function sourceHeader(source: string, fps = 30): RecordingHeader {
  return { format: 'skeleton-recording', version: 1, fps, units: 'mm', joints: SENSOR_JOINTS, source };
}

/**
 * The one way a failure becomes a SourceError: a SourceError stays as it is; a recording's
 * NOT_FOUND is SOURCE_NOT_FOUND and its other codes SOURCE_INVALID (the file breaks the format);
 * anything else is SOURCE_FAILED, prefixed with `context` when given.
 */
export function toSourceError(error: unknown, context = ''): SourceError {
  if (error instanceof SourceError) return error;
  if (error instanceof RecordingError) return new SourceError(error.code === 'NOT_FOUND' ? 'SOURCE_NOT_FOUND' : 'SOURCE_INVALID', error.message);
  const message = error instanceof Error ? error.message : String(error);
  return new SourceError('SOURCE_FAILED', context === '' ? message : `${context}: ${message}`);
}

/**
 * The events a source emits through: a consumer's exception in onFrame is reported through
 * onError (SOURCE_FAILED, naming the frame) and the source keeps running, whatever it is.
 */
export function guardEvents(events: SkeletonSourceEvents): SkeletonSourceEvents {
  return {
    onFrame(frame) {
      try {
        events.onFrame(frame);
      } catch (error) {
        events.onError(new SourceError('SOURCE_FAILED', `onFrame threw on frame ${frame.frame}: ${error instanceof Error ? error.message : String(error)}`));
      }
    },
    onError: (error) => events.onError(error),
    onEnd: () => events.onEnd(),
  };
}
