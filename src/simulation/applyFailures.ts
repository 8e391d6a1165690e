import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { FailureEpisode } from './failureEpisode';
import { applyBackwardsLegs } from './failures/applyBackwardsLegs';
import { applyInterference } from './failures/applyInterference';
import { applyJump } from './failures/applyJump';
import { applyOcclusion, type OcclusionMemory } from './failures/applyOcclusion';
import { applySwap } from './failures/applySwap';
import type { SensorFrameState } from './sensorFrameState';

/**
 * Applies every episode active in `state.frame`, in the order given (episodes of one scenario
 * never overlap in time; the order matters only for hand-made lists). The occlusion memory is
 * one buffer pair reused by consecutive occlusion episodes.
 */
export function applyFailures(episodes: readonly FailureEpisode[], state: SensorFrameState, memory: OcclusionMemory): void {
  for (const episode of episodes) {
    const index = state.frame - episode.start;
    if (index < 0 || index >= episode.frames) continue;
    switch (episode.kind) {
      case 'occlusion':
        applyOcclusion(episode, index, state, memory);
        break;
      case 'interference':
        applyInterference(episode, index, state);
        break;
      case 'backwardsLegs':
        applyBackwardsLegs(episode, index, state);
        break;
      case 'jump':
        applyJump(episode, state);
        break;
      case 'swap':
        applySwap(episode, state);
        break;
    }
  }
}

/** Allocates the occlusion memory. */
export function createOcclusionMemory(): OcclusionMemory {
  return { positions: new Float64Array(SENSOR_JOINT_COUNT * 3), orientations: new Float64Array(SENSOR_JOINT_COUNT * 4) };
}
