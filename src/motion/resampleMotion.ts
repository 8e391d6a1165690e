import { Quaternion } from 'three';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import type { CanonicalClip } from './bvhImport';

/**
 * Resamples a clip to `fps` (root positions linearly, rotations by shortest-arc slerp).
 * Output frame k is at time k / fps; the last output frame is at or before the last input frame.
 * Allocates the output clip.
 */
export function resampleMotion(clip: CanonicalClip, fps: number): CanonicalClip {
  if (clip.fps === fps) return { ...clip, rootPositions: clip.rootPositions.slice(), rotations: clip.rotations.slice() };
  const duration = (clip.frames - 1) / clip.fps;
  const frames = Math.floor(duration * fps + 1e-6) + 1;
  const rootPositions = new Float32Array(frames * 3);
  const rotations = new Float32Array(frames * BONE_COUNT * 4);
  const stride = BONE_COUNT * 4;
  for (let k = 0; k < frames; k++) {
    const source = (k / fps) * clip.fps;
    const i0 = Math.min(Math.floor(source), clip.frames - 1);
    const i1 = Math.min(i0 + 1, clip.frames - 1);
    const alpha = source - i0;
    for (let axis = 0; axis < 3; axis++) {
      rootPositions[k * 3 + axis] = clip.rootPositions[i0 * 3 + axis] * (1 - alpha) + clip.rootPositions[i1 * 3 + axis] * alpha;
    }
    for (let b = 0; b < BONE_COUNT; b++) {
      Quaternion.slerpFlat(rotations as unknown as number[], k * stride + b * 4, clip.rotations as unknown as number[], i0 * stride + b * 4, clip.rotations as unknown as number[], i1 * stride + b * 4, alpha);
    }
  }
  return { name: clip.name, fps, frames, rootPositions, rotations };
}
