import { formatFrameLine, formatHeaderLine } from '../recording/formatRecording';
import type { SimulatedRecording } from './simulateRecording';

/**
 * The recording as skeleton-recording v1 text, through the project's recording writer (its
 * rounding: positions 0.1 mm, confidences 0.001, quaternions 1e-4, t 0.001 ms). One '\n' after
 * every line. Pure; allocates the text.
 */
export function formatSimulatedRecording(recording: SimulatedRecording): string {
  const lines = [formatHeaderLine(recording.header)];
  for (const frame of recording.frames) lines.push(formatFrameLine(frame));
  return lines.join('\n') + '\n';
}
