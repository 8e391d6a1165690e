import { formatFrameLine } from '../recording/formatRecording';
import type { RecordedFrame } from '../recording/recordingTypes';
import type { ClientMessage, ServerMessage } from './messages';

/**
 * Encoding of wire messages. Frames are written with the recording writer's rounding
 * (0.1 mm positions, docs/recording.md) and always without `truth`.
 */

/** Serialises any non-frame message (hello, config, error) to its JSON text. */
export function encodeMessage(message: Exclude<ServerMessage, { type: 'frame' }> | Exclude<ClientMessage, { type: 'frame' }>): string {
  return JSON.stringify(message);
}

/**
 * The text of a server `frame` message. The bridge calls this once per room and frame and
 * sends the same bytes to every viewer. `truth` is dropped here whatever the input holds.
 */
export function encodeFrameMessage(room: string, seq: number, sentAt: number, frame: RecordedFrame): string {
  return `{"type":"frame","room":${JSON.stringify(room)},"seq":${seq},"sentAt":${sentAt},"frame":${formatFrameLine(frame, { includeTruth: false })}}`;
}

/** The text of a publisher's `frame` message. `truth` is dropped: it never leaves the machine. */
export function encodeClientFrameMessage(frame: RecordedFrame): string {
  return `{"type":"frame","frame":${formatFrameLine(frame, { includeTruth: false })}}`;
}
