import { Quaternion, Vector3 } from 'three';
import type { CanonicalClip } from '../../src/motion/bvhImport';
import { BONE_COUNT, BONE_INDEX, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';

/**
 * Canonical clips built in code for the simulator tests (no BVH files needed).
 * Layout as CanonicalClip: rootPositions [n×3] m, rotations [n×B×4] local x,y,z,w, 30 fps.
 */

/** A clip of `frames` frames in the T-pose (every rotation identity), standing at the rest root. */
export function tPoseClip(frames = 2): CanonicalClip {
  const rotations = new Float32Array(frames * BONE_COUNT * 4);
  for (let i = 3; i < rotations.length; i += 4) rotations[i] = 1;
  const rootPositions = new Float32Array(frames * 3);
  for (let f = 0; f < frames; f++) rootPositions.set(REST_ROOT_POSITION, f * 3);
  return { name: 'tpose', fps: 30, frames, rootPositions, rotations };
}

const axisX = new Vector3(1, 0, 0);
const axisY = new Vector3(0, 1, 0);
const axisZ = new Vector3(0, 0, 1);
const q = new Quaternion();

function setRotation(rotations: Float32Array, frame: number, bone: number, axis: Vector3, angle: number): void {
  q.setFromAxisAngle(axis, angle).toArray(rotations as unknown as number[], (frame * BONE_COUNT + bone) * 4);
}

/**
 * A person gesturing in place: arms swing between horizontal and 45° down (hands always well
 * away from the hips), elbows bend forward, knees bend up to 50° in a slow knee-bend (thighs
 * forward, hips lowered), and the body turns ±10° about the vertical. 30 fps, `seconds` long.
 */
export function gestureClip(seconds = 10): CanonicalClip {
  const fps = 30;
  const frames = Math.round(seconds * fps);
  const rotations = new Float32Array(frames * BONE_COUNT * 4);
  for (let i = 3; i < rotations.length; i += 4) rotations[i] = 1;
  const rootPositions = new Float32Array(frames * 3);
  const b = BONE_INDEX;
  for (let f = 0; f < frames; f++) {
    const t = f / fps;
    const armDown = (Math.PI / 8) * (1 + Math.sin(2 * Math.PI * 0.4 * t));
    setRotation(rotations, f, b.leftUpperArm, axisZ, -armDown);
    setRotation(rotations, f, b.rightUpperArm, axisZ, armDown * 0.8);
    const elbow = 0.6 + 0.5 * Math.sin(2 * Math.PI * 0.7 * t);
    setRotation(rotations, f, b.leftLowerArm, axisY, -elbow);
    setRotation(rotations, f, b.rightLowerArm, axisY, elbow);
    const knee = 0.1 + 0.35 * (1 - Math.cos(2 * Math.PI * 0.25 * t)) * 1.2;
    setRotation(rotations, f, b.leftUpperLeg, axisX, -knee / 2);
    setRotation(rotations, f, b.rightUpperLeg, axisX, -knee / 2);
    setRotation(rotations, f, b.leftLowerLeg, axisX, knee);
    setRotation(rotations, f, b.rightLowerLeg, axisX, knee);
    setRotation(rotations, f, b.leftFoot, axisX, -knee / 2);
    setRotation(rotations, f, b.rightFoot, axisX, -knee / 2);
    setRotation(rotations, f, b.hips, axisY, (10 * Math.PI) / 180 * Math.sin(2 * Math.PI * 0.1 * t));
    // Thigh and shin are 0.42 m: bending by k with the thighs at k/2 lowers the hips by 2·0.42·(1 − cos(k/2)).
    rootPositions[f * 3] = 0.02 * Math.sin(2 * Math.PI * 0.13 * t);
    rootPositions[f * 3 + 1] = REST_ROOT_POSITION[1] - 0.84 * (1 - Math.cos(knee / 2));
    rootPositions[f * 3 + 2] = 0.03 * Math.sin(2 * Math.PI * 0.07 * t);
  }
  return { name: 'gesture', fps, frames, rootPositions, rotations };
}
