import { SENSOR_JOINTS } from '../skeleton/sensorJoints';
import type { FailureEpisode } from './failureEpisode';
import { DEFAULT_SENSOR_PROFILE } from './sensorProfiles';
import type { SimulatedRecording } from './simulateRecording';

/** One episode in words, e.g. "occlusion leftArm lost frames 12–71". */
export function describeEpisode(episode: FailureEpisode): string {
  const span = `frames ${episode.start}–${episode.start + episode.frames - 1}`;
  switch (episode.kind) {
    case 'occlusion':
      return `occlusion ${episode.limb} ${episode.variant} ${span}`;
    case 'interference':
      return `interference ${episode.side} ${episode.includeElbow ? 'hand+elbow' : 'hand'} ${span}`;
    case 'backwardsLegs':
      return `backwards-legs ${episode.sides.join('+')} ≥${episode.minimumBendDegrees.toFixed(0)}° ${span}`;
    case 'jump':
      return `jump ${SENSOR_JOINTS[episode.joint]} ${Math.hypot(...episode.offsetMm).toFixed(0)} mm ${span}`;
    case 'swap':
      return `swap ${episode.pair} ${span}`;
  }
}

/** A summary for the tools' console output: frames, sensor profile (when not NiTE2), corrupted share, the episodes. */
export function describeRecording(recording: SimulatedRecording): string {
  const frames = recording.frames.length;
  const corruptFrames = recording.frames.filter((frame) => (frame.users[0]?.truth?.corrupt.length ?? 0) > 0).length;
  const profile = recording.settings.profile === DEFAULT_SENSOR_PROFILE ? '' : `, sensor profile ${recording.settings.profile}`;
  const lines = [`${frames} frames (${(frames / recording.settings.fps).toFixed(2)} s)${profile}, ${recording.episodes.length} failure episodes`];
  if (recording.frames[0]?.users[0]?.truth !== undefined) lines.push(`frames with corrupted joints: ${corruptFrames} (${((100 * corruptFrames) / Math.max(1, frames)).toFixed(1)}%)`);
  for (const episode of recording.episodes) lines.push(`  ${describeEpisode(episode)}`);
  return lines.join('\n');
}
