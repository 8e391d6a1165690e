import { Bone, Quaternion, Vector3, type QuaternionKeyframeTrack, type VectorKeyframeTrack } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { BONE_COUNT, BONE_PARENT, CANONICAL_BONES, REST_END_SITES, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { CMU_TO_CANONICAL } from './cmuSkeletonMap';
import { MotionImportError } from './MotionImportError';
import { alignClipToFloor } from './alignToFloor';
import { resampleMotion } from './resampleMotion';

/**
 * A motion clip on the canonical skeleton.
 * Layout: rootPositions [n×3] metres (canonical world: y up, facing +z),
 *         rotations [n×B×4] local canonical rotations x,y,z,w (CANONICAL_BONES order), at `fps`.
 */
export interface CanonicalClip {
  name: string;
  fps: number;
  frames: number;
  rootPositions: Float32Array;
  rotations: Float32Array;
}

export interface BvhImportOptions {
  /** Used in error messages and as the clip name. */
  name: string;
  /** Override the file's frame rate (some converted files say 120 fps for 60 fps captures). */
  sourceFps?: number;
  /** Drop a leading T-pose frame: 'auto' drops frame 0 when every joint rotation in it is zero. */
  dropTPose?: 'auto' | boolean;
  /** Output frame rate (the database and the sensor run at 30 fps). */
  fps?: number;
}

export interface BvhImportResult {
  clip: CanonicalClip;
  sourceFps: number;
  sourceFrames: number;
  droppedTPose: boolean;
}

const END_SITE = 'ENDSITE';

/**
 * Imports one BVH file with CMU/Hahne joint names onto the canonical skeleton: parses it with
 * three.js's BVHLoader, retargets rotations through the rest poses (a canonical pose of
 * identity rotations is the T-pose), converts units, scales the root to canonical proportions,
 * puts the feet on the floor and resamples to `fps`. Allocates (offline tool path).
 */
export function importBvh(text: string, options: BvhImportOptions): BvhImportResult {
  const name = options.name;
  let parsed: ReturnType<BVHLoader['parse']>;
  try {
    parsed = new BVHLoader().parse(text);
  } catch (error) {
    throw new MotionImportError('BVH_PARSE_FAILED', `${name}: not a readable BVH file (${(error as Error).message}); check that it has HIERARCHY and MOTION sections`);
  }
  const bones = parsed.skeleton.bones;
  const boneIndex = new Map<string, number>();
  bones.forEach((bone, index) => {
    const key = bone.name === END_SITE && bone.parent instanceof Bone ? `${bone.parent.name}/end` : bone.name;
    boneIndex.set(key, index);
  });
  const parentOf = bones.map((bone) => (bone.parent instanceof Bone ? bones.indexOf(bone.parent) : -1));

  for (const bone of CANONICAL_BONES) {
    const { source, target } = CMU_TO_CANONICAL[bone];
    for (const joint of target === null ? [source] : [source, target]) {
      if (!boneIndex.has(joint)) {
        throw new MotionImportError('BVH_MISSING_JOINT', `${name}: joint "${joint}" is missing; the importer expects CMU joint names as in B. Hahne's conversion (Hips, LowerBack, Spine, Spine1, Neck, Neck1, Head, LeftShoulder, LeftArm, …)`);
      }
    }
  }

  const tracks = new Map(parsed.clip.tracks.map((track) => [track.name, track]));
  const rootTrack = tracks.get(`${bones[0].name}.position`) as VectorKeyframeTrack | undefined;
  const frameCount = rootTrack ? rootTrack.times.length : 0;
  if (!rootTrack || frameCount < 2) {
    throw new MotionImportError('BVH_NO_FRAMES', `${name}: the MOTION section has fewer than 2 frames; nothing to import`);
  }
  const fileFps = wholeFrameRate(1 / (rootTrack.times[1] - rootTrack.times[0]));
  const sourceFps = options.sourceFps ?? fileFps;
  if (!Number.isFinite(sourceFps) || sourceFps <= 0 || sourceFps > 1000) {
    throw new MotionImportError('BVH_BAD_FRAME_RATE', `${name}: frame rate ${sourceFps} is not usable; give one between 1 and 1000 fps with a per-file override`);
  }
  const rotationTracks = bones.map((bone) => tracks.get(`${bone.name}.quaternion`) as QuaternionKeyframeTrack | undefined);

  const dropTPose = options.dropTPose ?? 'auto';
  const firstIsTPose = bones.every((_, index) => {
    const track = rotationTracks[index];
    if (!track || index === 0) return true;
    return Math.abs(track.values[0]) < 1e-6 && Math.abs(track.values[1]) < 1e-6 && Math.abs(track.values[2]) < 1e-6;
  });
  const droppedTPose = dropTPose === true || (dropTPose === 'auto' && firstIsTPose);
  const first = droppedTPose ? 1 : 0;
  const sourceFrames = frameCount - first;

  // Rest world positions of the BVH joints (BVH rest rotations are identity: offsets add up).
  const restWorld = bones.map(() => new Vector3());
  bones.forEach((bone, index) => {
    if (parentOf[index] >= 0) restWorld[index].copy(restWorld[parentOf[index]]).add(bone.position);
  });

  // Per canonical bone: the source joint and the alignment A with A · canonicalDir = sourceDir.
  const sourceOf = new Int32Array(BONE_COUNT);
  const alignment = CANONICAL_BONES.map(() => new Quaternion());
  CANONICAL_BONES.forEach((bone, c) => {
    const { source, target } = CMU_TO_CANONICAL[bone];
    sourceOf[c] = boneIndex.get(source)!;
    if (target === null) return;
    const sourceDir = restWorld[boneIndex.get(target)!].clone().sub(restWorld[sourceOf[c]]).normalize();
    const canonicalDir = new Vector3(REST_END_SITES[c * 3], REST_END_SITES[c * 3 + 1], REST_END_SITES[c * 3 + 2]).normalize();
    alignment[c].setFromUnitVectors(canonicalDir, sourceDir);
  });

  // Root scale: the canonical leg length (metres) over the source's (file units), so the canonical
  // feet track the floor whatever unit the file uses.
  const legLength = (upLeg: string, foot: string) => restWorld[boneIndex.get(foot)!].distanceTo(restWorld[boneIndex.get(upLeg)!]);
  const sourceLeg = 0.5 * (legLength('LeftUpLeg', 'LeftFoot') + legLength('RightUpLeg', 'RightFoot'));
  const canonicalLeg = Math.hypot(REST_OFFSETS[15 * 3 + 1], REST_OFFSETS[16 * 3 + 1]) === 0 ? 1 : Math.abs(REST_OFFSETS[15 * 3 + 1]) + Math.abs(REST_OFFSETS[16 * 3 + 1]);
  const rootScale = canonicalLeg / sourceLeg;

  const rotations = new Float32Array(sourceFrames * BONE_COUNT * 4);
  const rootPositions = new Float32Array(sourceFrames * 3);
  const sourceWorld = bones.map(() => new Quaternion());
  const canonicalWorld = CANONICAL_BONES.map(() => new Quaternion());
  const local = new Quaternion();
  const inverseParent = new Quaternion();
  for (let f = 0; f < sourceFrames; f++) {
    const frame = f + first;
    for (let b = 0; b < bones.length; b++) {
      const track = rotationTracks[b];
      if (track) local.fromArray(track.values as unknown as number[], frame * 4);
      else local.identity();
      if (parentOf[b] >= 0) sourceWorld[b].multiplyQuaternions(sourceWorld[parentOf[b]], local);
      else sourceWorld[b].copy(local);
    }
    for (let c = 0; c < BONE_COUNT; c++) {
      canonicalWorld[c].multiplyQuaternions(sourceWorld[sourceOf[c]], alignment[c]);
      const parent = BONE_PARENT[c];
      if (parent >= 0) local.copy(inverseParent.copy(canonicalWorld[parent]).invert()).multiply(canonicalWorld[c]);
      else local.copy(canonicalWorld[c]);
      local.normalize().toArray(rotations as unknown as number[], (f * BONE_COUNT + c) * 4);
    }
    rootPositions[f * 3] = rootTrack.values[frame * 3] * rootScale;
    rootPositions[f * 3 + 1] = rootTrack.values[frame * 3 + 1] * rootScale;
    rootPositions[f * 3 + 2] = rootTrack.values[frame * 3 + 2] * rootScale;
  }

  const sourceClip: CanonicalClip = { name, fps: sourceFps, frames: sourceFrames, rootPositions, rotations };
  const clip = resampleMotion(sourceClip, options.fps ?? 30);
  alignClipToFloor(clip);
  return { clip, sourceFps, sourceFrames, droppedTPose };
}

/**
 * A BVH "Frame Time" is printed with a few decimals (CMU: 0.0083333), so its inverse misses the
 * intended whole rate (120.0005 fps), and resampling would lose the clip's last frame to the
 * difference. Rates within 1e-4 (relative) of a whole number are taken as that number.
 */
export function wholeFrameRate(fps: number): number {
  const whole = Math.round(fps);
  return whole > 0 && Math.abs(fps - whole) <= whole * 1e-4 ? whole : fps;
}
