import { importBvh } from '../motion/bvhImport';
import { parseRecordingText } from '../recording/parseRecordingLine';
import { formatSimulatedRecording } from './formatSimulatedRecording';
import type { SimulateCommand } from './parseSimulateArgs';
import { simulateRecording, type SimulatedRecording } from './simulateRecording';

/**
 * One simulate command on the text of its BVH file: import (30 fps, canonical skeleton),
 * simulate, format, and check the text with the recording reader before anyone writes it.
 * Pure (the caller reads and writes the files). Throws MotionImportError, SimulationError,
 * or RecordingError (the latter would be a simulator bug).
 */
export function simulateFromBvh(command: SimulateCommand, bvhText: string): { recording: SimulatedRecording; text: string } {
  const name = command.options.clipName ?? 'clip';
  const { clip } = importBvh(bvhText, { name, sourceFps: command.sourceFps, fps: 30 });
  const recording = simulateRecording(clip, command.options);
  const text = formatSimulatedRecording(recording);
  parseRecordingText(text, command.out);
  return { recording, text };
}
