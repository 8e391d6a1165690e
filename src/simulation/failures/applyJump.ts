import type { JumpEpisode } from '../failureEpisode';
import { moveJointTo, type SensorFrameState } from '../sensorFrameState';

/** Applies a jump: the joint is reported at its true position plus the episode's fixed offset. */
export function applyJump(episode: JumpEpisode, state: SensorFrameState): void {
  const p = episode.joint * 3;
  const t = state.truth;
  moveJointTo(state, episode.joint, t[p] + episode.offsetMm[0], t[p + 1] + episode.offsetMm[1], t[p + 2] + episode.offsetMm[2]);
}
