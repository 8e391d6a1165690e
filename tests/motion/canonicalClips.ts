import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import type { CanonicalClip } from '../../src/motion/bvhImport';
import { axisAngle, multiply } from '../math/quaternionHelpers';

/**
 * Synthetic canonical clips for the motion and database tests (fixtures made in code):
 * every bone swings sinusoidally about its own axis with its own period and phase, the hips
 * turn (heading) and walk, so segmentation, means and heading removal all have work to do.
 */
export function sinusoidalClip(name: string, frames: number, seed: number, fps = 30): CanonicalClip {
  const rotations = new Float32Array(frames * BONE_COUNT * 4);
  const rootPositions = new Float32Array(frames * 3);
  for (let f = 0; f < frames; f++) {
    const t = f / fps;
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const axis: [number, number, number] = [Math.sin(bone + seed), Math.cos(2 * bone + seed), Math.sin(3 * bone - seed)];
      const amplitude = bone === BONE_INDEX.hips ? 0.05 : 0.2;
      const angle = amplitude * Math.sin(2 * Math.PI * (0.2 + 0.03 * bone + 0.1 * seed) * t + bone);
      let q = axisAngle(axis, angle);
      // The hips also turn slowly about +y: the body-space values must not depend on it.
      if (bone === BONE_INDEX.hips) q = multiply(axisAngle([0, 1, 0], 0.8 * Math.sin(0.5 * t) + seed), q);
      rotations.set(q, (f * BONE_COUNT + bone) * 4);
    }
    rootPositions.set([0.3 * Math.sin(0.7 * t) + seed, 0.95 + 0.03 * Math.sin(3 * t), 0.2 * t - seed], f * 3);
  }
  return { name, fps, frames, rootPositions, rotations };
}

/** A deep copy, to check that a function leaves its input clip unchanged. */
export function copyClip(clip: CanonicalClip): CanonicalClip {
  return { ...clip, rootPositions: clip.rootPositions.slice(), rotations: clip.rotations.slice() };
}

/** A clip of `frames` copies of one pose: identity rotations (the T-pose) at `root`. */
export function restClip(name: string, frames: number, root: readonly [number, number, number], fps = 30): CanonicalClip {
  const rotations = new Float32Array(frames * BONE_COUNT * 4);
  for (let i = 0; i < frames * BONE_COUNT; i++) rotations[i * 4 + 3] = 1;
  const rootPositions = new Float32Array(frames * 3);
  for (let f = 0; f < frames; f++) rootPositions.set(root, f * 3);
  return { name, fps, frames, rootPositions, rotations };
}
