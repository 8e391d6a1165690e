import { SENSOR_JOINTS } from '../skeleton/sensorJoints';
import type { FailureEpisode } from './failureEpisode';
import type { HiddenStretch } from './failures/applyBodyOcclusion';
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

/** A stretch hidden behind other people in words, e.g. "hidden behind person 1: 9 joints lost frames 40–71". */
export function describeHiddenStretch(stretch: HiddenStretch): string {
  const behind = stretch.occluders.map((person) => `person ${person + 1}`).join(' and ');
  return `hidden behind ${behind}: ${stretch.joints.length} joint${stretch.joints.length === 1 ? '' : 's'} ${stretch.variant} frames ${stretch.start}–${stretch.start + stretch.frames - 1}`;
}

/**
 * A summary for the tools' console output: frames, sensor profile (when not NiTE2), corrupted
 * share, the episodes; with several people the same per person, what hid them, and the id swaps.
 */
export function describeRecording(recording: SimulatedRecording): string {
  if (recording.people.length > 1) return describeGroup(recording);
  const frames = recording.frames.length;
  const corruptFrames = recording.frames.filter((frame) => (frame.users[0]?.truth?.corrupt.length ?? 0) > 0).length;
  const profile = recording.settings.profile === DEFAULT_SENSOR_PROFILE ? '' : `, sensor profile ${recording.settings.profile}`;
  const lines = [`${frames} frames (${(frames / recording.settings.fps).toFixed(2)} s)${profile}, ${recording.episodes.length} failure episodes`];
  if (recording.frames[0]?.users[0]?.truth !== undefined) lines.push(`frames with corrupted joints: ${corruptFrames} (${((100 * corruptFrames) / Math.max(1, frames)).toFixed(1)}%)`);
  for (const episode of recording.episodes) lines.push(`  ${describeEpisode(episode)}`);
  return lines.join('\n');
}

function describeGroup(recording: SimulatedRecording): string {
  const frames = recording.frames.length;
  const withTruth = recording.frames[0]?.users[0]?.truth !== undefined;
  const profile = recording.settings.profile === DEFAULT_SENSOR_PROFILE ? '' : `, sensor profile ${recording.settings.profile}`;
  const swaps = recording.idSwaps.length;
  const lines = [`${frames} frames (${(frames / recording.settings.fps).toFixed(2)} s)${profile}, ${recording.people.length} people, ids exchanged ${swaps} time${swaps === 1 ? '' : 's'}`];
  recording.people.forEach((person, index) => {
    const corrupt = withTruth ? `, frames with corrupted joints: ${person.corruptFrames} (${((100 * person.corruptFrames) / Math.max(1, frames)).toFixed(1)}%)` : '';
    lines.push(`person ${index + 1} (id ${index + 1} at the start, clip ${person.settings.clip}): ${person.episodes.length} failure episodes${corrupt}`);
    for (const episode of person.episodes) lines.push(`  ${describeEpisode(episode)}`);
    for (const stretch of person.hidden) lines.push(`  ${describeHiddenStretch(stretch)}`);
  });
  for (const swap of recording.idSwaps) lines.push(`ids of person ${swap.people[0] + 1} and person ${swap.people[1] + 1} exchanged at frame ${swap.frame}`);
  return lines.join('\n');
}
