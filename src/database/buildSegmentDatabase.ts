import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, BONE_PARENT, CANONICAL_BONES, REST_END_SITES, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { headingOf, removeHeading } from '../math/heading';
import { averageQuaternions } from '../math/quaternionAverage';
import { octahedralCell } from '../math/octahedral';
import type { CanonicalClip } from '../motion/bvhImport';
import { bodyCentredPositions } from '../motion/bodyCentredPositions';
import { segmentClip, type SegmentationThresholds } from '../motion/segmentation';
import { MotionImportError } from '../motion/MotionImportError';
import { decodeRotation, encodeRotation, ROTATION_BYTES } from './rotationCodec';
import { COVERAGE_GRID } from './segmentsFormat';
import type { SegmentDatabaseContent } from './SegmentDatabase';
import { percentile } from '../math/statistics';

/** Foot speed under which a foot counts as planted, m/s (motion-matching.md). */
export const CONTACT_SPEED = 0.15;
/** Toe or ankle height above its standing height under which a foot can be planted, metres. */
export const CONTACT_HEIGHT = 0.05;

/**
 * Builds the segment database from canonical clips (all at the same fps): segmentation
 * (equations 2 and 3), packed rotations, root positions, foot contacts, per-segment mean
 * rotations and their bounding boxes, and per-bone motion limits and direction coverage.
 * Offline tool path: allocates freely, deterministic for the same input.
 */
export function buildSegmentDatabase(clips: CanonicalClip[], thresholds: SegmentationThresholds): SegmentDatabaseContent {
  if (clips.length === 0) throw new RangeError('no clips to build a segment database from');
  const fps = clips[0].fps;
  for (const clip of clips) if (clip.fps !== fps) throw new RangeError(`clip ${clip.name} is at ${clip.fps} fps, the others at ${fps}`);
  const frames = clips.reduce((sum, clip) => sum + clip.frames, 0);
  const rotations = new Uint8Array(frames * BONE_COUNT * ROTATION_BYTES);
  const rootPositions = new Int16Array(frames * 3);
  const contacts = new Uint8Array(frames);
  const clipRanges = new Int32Array(clips.length * 2);
  const segments: number[] = [];
  const bodyRotations = new Float32Array(frames * BONE_COUNT * 4);

  let base = 0;
  clips.forEach((clip, clipIndex) => {
    clipRanges[clipIndex * 2] = base;
    clipRanges[clipIndex * 2 + 1] = base + clip.frames;
    const positions = bodyCentredPositions(clip);
    const ranges = segmentClip(positions, clip.frames, BONE_COUNT, thresholds);
    for (let i = 0; i < ranges.length; i += 2) segments.push(base + ranges[i], base + ranges[i + 1], clipIndex);
    fillFrames(clip, base, rotations, rootPositions, bodyRotations);
    fillContacts(clip, base, contacts);
    base += clip.frames;
  });

  const segmentCount = segments.length / 3;
  const segmentRanges = Int32Array.from(segments);
  const segmentMeans = new Uint8Array(segmentCount * BONE_COUNT * ROTATION_BYTES);
  const mean = new Float64Array(4);
  for (let s = 0; s < segmentCount; s++) {
    const start = segmentRanges[s * 3];
    const count = segmentRanges[s * 3 + 1] - start;
    for (let b = 0; b < BONE_COUNT; b++) {
      averageQuaternions(bodyRotations, (start * BONE_COUNT + b) * 4, count, BONE_COUNT * 4, mean, 0);
      encodeRotation(mean, 0, segmentMeans, (s * BONE_COUNT + b) * ROTATION_BYTES);
    }
  }

  return {
    meta: { fps, clips: clips.map((clip) => clip.name), thresholds: { ...thresholds }, rotationCodec: 'smallest-three-12bit', rootUnits: 'mm', bones: CANONICAL_BONES },
    rotations,
    rootPositions,
    contacts,
    clipRanges,
    segmentRanges,
    segmentMeans,
    limits: motionLimits(rotations, clipRanges, fps),
    coverage: directionCoverage(rotations, frames),
  };
}

/** Packs rotations, writes root positions (mm) and the body-space rotations used for means. */
function fillFrames(clip: CanonicalClip, base: number, rotations: Uint8Array, rootPositions: Int16Array, bodyRotations: Float32Array): void {
  const stride = BONE_COUNT * 4;
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const x0 = clip.rootPositions[0];
  const z0 = clip.rootPositions[2];
  for (let f = 0; f < clip.frames; f++) {
    const frame = base + f;
    for (let b = 0; b < BONE_COUNT; b++) encodeRotation(clip.rotations, f * stride + b * 4, rotations, (frame * BONE_COUNT + b) * ROTATION_BYTES);
    const root = [clip.rootPositions[f * 3] - x0, clip.rootPositions[f * 3 + 1], clip.rootPositions[f * 3 + 2] - z0];
    for (let axis = 0; axis < 3; axis++) {
      const mm = Math.round(root[axis] * 1000);
      if (mm < -32767 || mm > 32767) {
        throw new MotionImportError('BVH_ROOT_OUT_OF_RANGE', `${clip.name}: frame ${f} moves the root ${(root[axis]).toFixed(1)} m from the clip start; at most 32.7 m is stored — cut the clip into shorter files`);
      }
      rootPositions[frame * 3 + axis] = mm;
    }
    forwardKinematics(clip.rotations, [0, 0, 0], REST_OFFSETS, positions, world, f * stride);
    const heading = headingOf(world, BONE_INDEX.hips * 4);
    for (let b = 0; b < BONE_COUNT; b++) removeHeading(world, b * 4, heading, bodyRotations, (frame * BONE_COUNT + b) * 4);
  }
}

/** Foot contacts: toe and ankle slower than CONTACT_SPEED and near the floor, then a 5-frame median. */
function fillContacts(clip: CanonicalClip, base: number, contacts: Uint8Array): void {
  const stride = BONE_COUNT * 4;
  const positions = new Float32Array(clip.frames * BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  for (let f = 0; f < clip.frames; f++) {
    forwardKinematics(clip.rotations, clip.rootPositions.subarray(f * 3, f * 3 + 3), REST_OFFSETS, positions.subarray(f * BONE_COUNT * 3, (f + 1) * BONE_COUNT * 3), world, f * stride);
  }
  const raw = new Uint8Array(clip.frames);
  const feet = [
    { bit: 1, toe: BONE_INDEX.leftToes, ankle: BONE_INDEX.leftFoot },
    { bit: 2, toe: BONE_INDEX.rightToes, ankle: BONE_INDEX.rightFoot },
  ];
  let lowestToe = Infinity;
  for (let f = 0; f < clip.frames; f++) for (const foot of feet) lowestToe = Math.min(lowestToe, positions[(f * BONE_COUNT + foot.toe) * 3 + 1]);
  for (let f = 0; f < clip.frames; f++) {
    const previous = Math.max(0, f - 1);
    const next = Math.min(clip.frames - 1, f + 1);
    const dt = (next - previous) / clip.fps || 1;
    for (const foot of feet) {
      const toe = (f * BONE_COUNT + foot.toe) * 3;
      const speedOf = (bone: number) => {
        const a = (previous * BONE_COUNT + bone) * 3;
        const b = (next * BONE_COUNT + bone) * 3;
        return Math.hypot(positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]) / dt;
      };
      const low = positions[toe + 1] - lowestToe < CONTACT_HEIGHT;
      if (low && speedOf(foot.toe) < CONTACT_SPEED && speedOf(foot.ankle) < CONTACT_SPEED * 2) raw[f] |= foot.bit;
    }
  }
  for (let f = 0; f < clip.frames; f++) {
    for (const foot of feet) {
      let votes = 0;
      let count = 0;
      for (let k = Math.max(0, f - 2); k <= Math.min(clip.frames - 1, f + 2); k++, count++) if (raw[k] & foot.bit) votes++;
      if (votes * 2 > count) contacts[base + f] |= foot.bit;
    }
  }
}

/** Per bone: p99.9 and maximum angular speed and acceleration of the local rotation, within clips. */
function motionLimits(rotations: Uint8Array, clipRanges: Int32Array, fps: number): Float32Array {
  const limits = new Float32Array(BONE_COUNT * 4);
  const a = new Quaternion();
  const b = new Quaternion();
  const buffer = new Float32Array(4);
  const omega = new Vector3();
  const previousOmega = new Vector3();
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const speeds: number[] = [];
    const accelerations: number[] = [];
    for (let c = 0; c < clipRanges.length / 2; c++) {
      for (let f = clipRanges[c * 2] + 1; f < clipRanges[c * 2 + 1]; f++) {
        decodeRotation(rotations, ((f - 1) * BONE_COUNT + bone) * ROTATION_BYTES, buffer, 0);
        a.fromArray(buffer as unknown as number[]);
        decodeRotation(rotations, (f * BONE_COUNT + bone) * ROTATION_BYTES, buffer, 0);
        b.fromArray(buffer as unknown as number[]);
        // Relative rotation a⁻¹·b as a scaled axis: the angular velocity in the bone's parent frame.
        const delta = a.invert().multiply(b);
        if (delta.w < 0) delta.set(-delta.x, -delta.y, -delta.z, -delta.w);
        const angle = 2 * Math.acos(Math.min(1, delta.w));
        const s = Math.sqrt(Math.max(1e-12, 1 - delta.w * delta.w));
        omega.set(delta.x / s, delta.y / s, delta.z / s).multiplyScalar(angle * fps);
        speeds.push(omega.length());
        if (f > clipRanges[c * 2] + 1) accelerations.push(omega.distanceTo(previousOmega) * fps);
        previousOmega.copy(omega);
      }
    }
    speeds.sort((x, y) => x - y);
    accelerations.sort((x, y) => x - y);
    limits[bone * 4] = percentile(speeds, 0.999) ?? 0;
    limits[bone * 4 + 1] = percentile(accelerations, 0.999) ?? 0;
    limits[bone * 4 + 2] = speeds.length ? speeds[speeds.length - 1] : 0;
    limits[bone * 4 + 3] = accelerations.length ? accelerations[accelerations.length - 1] : 0;
  }
  return limits;
}

/** Per bone: frames whose bone direction (in the parent's frame) falls in each octahedral cell. */
function directionCoverage(rotations: Uint8Array, frames: number): Uint8Array {
  const coverage = new Uint8Array(BONE_COUNT * COVERAGE_GRID * COVERAGE_GRID);
  const q = new Float32Array(4);
  const heading = new Float32Array(4);
  const direction = new Vector3();
  const rotation = new Quaternion();
  for (let f = 0; f < frames; f++) {
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      decodeRotation(rotations, (f * BONE_COUNT + bone) * ROTATION_BYTES, q, 0);
      if (BONE_PARENT[bone] < 0) {
        removeHeading(q, 0, headingOf(q, 0), heading, 0);
        q.set(heading);
      }
      direction.set(REST_END_SITES[bone * 3], REST_END_SITES[bone * 3 + 1], REST_END_SITES[bone * 3 + 2]).normalize();
      direction.applyQuaternion(rotation.fromArray(q as unknown as number[]));
      const cell = bone * COVERAGE_GRID * COVERAGE_GRID + octahedralCell(direction.x, direction.y, direction.z, COVERAGE_GRID);
      if (coverage[cell] < 255) coverage[cell]++;
    }
  }
  return coverage;
}
