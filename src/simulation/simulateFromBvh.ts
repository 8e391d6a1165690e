import { importBvh } from '../motion/bvhImport';
import { parseRecordingText } from '../recording/parseRecordingLine';
import { formatSimulatedRecording } from './formatSimulatedRecording';
import { bvhClipName, type SimulateCommand } from './parseSimulateArgs';
import { simulateRecording, type SimulatedRecording } from './simulateRecording';
import { SimulationError } from './SimulationError';

/**
 * One simulate command on the text of its BVH file(s): import (30 fps, canonical skeleton),
 * simulate, format, and check the text with the recording reader before anyone writes it.
 * `moreBvhTexts` are the texts of `command.moreBvh`, in the same order. Pure (the caller reads
 * and writes the files). Throws MotionImportError, SimulationError, or RecordingError (the
 * latter would be a simulator bug).
 */
export function simulateFromBvh(command: SimulateCommand, bvhText: string, moreBvhTexts: readonly string[] = []): { recording: SimulatedRecording; text: string } {
  const morePaths = command.moreBvh ?? [];
  if (moreBvhTexts.length !== morePaths.length) throw new SimulationError('BAD_OPTION', `${morePaths.length + 1} --bvh files named but ${moreBvhTexts.length + 1} read; read every --bvh file`);
  const name = command.options.clipName ?? 'clip';
  const { clip } = importBvh(bvhText, { name, sourceFps: command.sourceFps, fps: 30 });
  const more = moreBvhTexts.map((text, index) => importBvh(text, { name: bvhClipName(morePaths[index]), sourceFps: command.sourceFps, fps: 30 }).clip);
  const recording = simulateRecording(more.length === 0 ? clip : [clip, ...more], command.options);
  const text = formatSimulatedRecording(recording);
  parseRecordingText(text, command.out);
  return { recording, text };
}
