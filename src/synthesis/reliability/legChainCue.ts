import { BONE_COUNT, REST_OFFSETS } from '../../skeleton/canonicalSkeleton';
import { posedSensorJoints } from '../../skeleton/restPose';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SegmentDatabase } from '../../database/SegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from '../../database/rotationCodec';

/**
 * Cue (c), the range of motion of a whole leg chain: where the knee and the foot are relative to
 * the hip, in the pelvis frame (left = left hip − right hip; up = mid-hip → neck made
 * perpendicular; forward = left × up), in units of the person's own leg length (thigh + shin),
 * must be a place the stored motion puts them. Bone-by-bone coverage (coverageCue.ts) sees each
 * bone in its parent's frame, where a shin folded 100° behind a hanging thigh, or a leg thrown
 * back with the foot lifted behind the body, is an ordinary bend; the chain as a whole is not.
 * It does not depend on one failure's shape: any knee or foot the database never places there
 * fails, whatever moved it.
 *
 * The grid: a VOXELS³ occupancy grid over [−EXTENT, EXTENT]³ leg lengths (cells of 0.12), one for the
 * knee and one for the foot; the right leg is mirrored onto the left (x → −x) so both legs use
 * both legs' motion. A breadth-first distance map (26-neighbour steps) gives each voxel's
 * distance to the nearest voxel the database filled; the score is that distance ÷ (dilation + 1).
 *
 * Layout: positions [15×3] metres (canonical), grids [2 × VOXELS³] (knee, foot), outScore [15].
 */
export const LEG_CHAIN_VOXELS = 20;
/** Half the grid's side, leg lengths. */
export const LEG_CHAIN_EXTENT = 1.2;
const CELLS = LEG_CHAIN_VOXELS ** 3;
/** Database frames sampled for the grids (evenly spread). */
export const LEG_CHAIN_SAMPLES = 20000;
const UNREACHED = 255;

/** Pelvis-frame scratch (module-level: the per-frame path allocates nothing). */
const frame = new Float64Array(9);

/** Writes the pelvis frame (left, up, forward: 3 unit vectors) into out [9]; false when degenerate. */
function pelvisFrame(p: ArrayLike<number>, out: Float64Array): boolean {
  const l = SENSOR_INDEX.leftHip * 3;
  const r = SENSOR_INDEX.rightHip * 3;
  const n = SENSOR_INDEX.neck * 3;
  let lx = p[l] - p[r];
  let ly = p[l + 1] - p[r + 1];
  let lz = p[l + 2] - p[r + 2];
  const ll = Math.hypot(lx, ly, lz);
  if (!(ll > 1e-6)) return false;
  lx /= ll;
  ly /= ll;
  lz /= ll;
  let ux = p[n] - (p[l] + p[r]) / 2;
  let uy = p[n + 1] - (p[l + 1] + p[r + 1]) / 2;
  let uz = p[n + 2] - (p[l + 2] + p[r + 2]) / 2;
  const along = ux * lx + uy * ly + uz * lz;
  ux -= along * lx;
  uy -= along * ly;
  uz -= along * lz;
  const ul = Math.hypot(ux, uy, uz);
  if (!(ul > 1e-6)) return false;
  ux /= ul;
  uy /= ul;
  uz /= ul;
  out[0] = lx;
  out[1] = ly;
  out[2] = lz;
  out[3] = ux;
  out[4] = uy;
  out[5] = uz;
  out[6] = ly * uz - lz * uy;
  out[7] = lz * ux - lx * uz;
  out[8] = lx * uy - ly * ux;
  return true;
}

/** Voxel of joint j relative to hip h in the pelvis frame, in units of `legLength` (clamped into the grid). */
function voxelOf(p: ArrayLike<number>, h: number, j: number, legLength: number, mirror: number, axes: Float64Array): number {
  const dx = p[j * 3] - p[h * 3];
  const dy = p[j * 3 + 1] - p[h * 3 + 1];
  const dz = p[j * 3 + 2] - p[h * 3 + 2];
  let index = 0;
  for (let axis = 0; axis < 3; axis++) {
    let value = (dx * axes[axis * 3] + dy * axes[axis * 3 + 1] + dz * axes[axis * 3 + 2]) / legLength;
    if (axis === 0) value *= mirror;
    // Noise and a straight leg put the foot a little beyond one leg length: clamp to the edge voxels.
    const cell = Math.min(LEG_CHAIN_VOXELS - 1, Math.max(0, Math.floor(((value + LEG_CHAIN_EXTENT) / (2 * LEG_CHAIN_EXTENT)) * LEG_CHAIN_VOXELS)));
    index = index * LEG_CHAIN_VOXELS + cell;
  }
  return index;
}

const LEGS = [
  { hip: SENSOR_INDEX.leftHip, knee: SENSOR_INDEX.leftKnee, foot: SENSOR_INDEX.leftFoot, mirror: 1 },
  { hip: SENSOR_INDEX.rightHip, knee: SENSOR_INDEX.rightKnee, foot: SENSOR_INDEX.rightFoot, mirror: -1 },
] as const;

const cache = new WeakMap<SegmentDatabase, Uint8Array>();

/**
 * The distance maps [2 × VOXELS³] (knee, foot) of a database, built on first use from up to
 * LEG_CHAIN_SAMPLES of its frames (forward kinematics with canonical proportions) and cached.
 * Allocates (construction time, a few tens of ms).
 */
export function legChainDistance(database: SegmentDatabase): Uint8Array {
  const cached = cache.get(database);
  if (cached) return cached;
  const distance = new Uint8Array(2 * CELLS).fill(UNREACHED);
  const rotations = new Float32Array(BONE_COUNT * 4);
  const root = new Float32Array(3);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const axes = new Float64Array(9);
  const frames = database.frames;
  const step = Math.max(1, frames / LEG_CHAIN_SAMPLES);
  for (let k = 0; k * step < frames; k++) {
    const f = Math.floor(k * step);
    for (let b = 0; b < BONE_COUNT; b++) decodeRotation(database.rotations, (f * BONE_COUNT + b) * ROTATION_BYTES, rotations, b * 4);
    posedSensorJoints(rotations, root, REST_OFFSETS, joints);
    if (!pelvisFrame(joints, axes)) continue;
    for (const leg of LEGS) {
      const length = dist(joints, leg.hip, leg.knee) + dist(joints, leg.knee, leg.foot);
      const knee = voxelOf(joints, leg.hip, leg.knee, length, leg.mirror, axes);
      const foot = voxelOf(joints, leg.hip, leg.foot, length, leg.mirror, axes);
      distance[knee] = 0;
      distance[CELLS + foot] = 0;
    }
  }
  if (frames > 0) for (let grid = 0; grid < 2; grid++) spreadDistance(distance, grid * CELLS);
  cache.set(database, distance);
  return distance;
}

function dist(p: ArrayLike<number>, a: number, b: number): number {
  return Math.hypot(p[a * 3] - p[b * 3], p[a * 3 + 1] - p[b * 3 + 1], p[a * 3 + 2] - p[b * 3 + 2]);
}

/** Multi-source breadth-first distances (26-neighbour steps) from the zero voxels of one grid. */
function spreadDistance(distance: Uint8Array, offset: number): void {
  const n = LEG_CHAIN_VOXELS;
  const queue = new Int32Array(CELLS);
  let head = 0;
  let tail = 0;
  for (let c = 0; c < CELLS; c++) if (distance[offset + c] === 0) queue[tail++] = c;
  while (head < tail) {
    const c = queue[head++];
    const x = Math.floor(c / (n * n));
    const y = Math.floor(c / n) % n;
    const z = c % n;
    const next = distance[offset + c] + 1;
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (let dz = -1; dz <= 1; dz++) {
          const X = x + dx;
          const Y = y + dy;
          const Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= n || Y >= n || Z >= n) continue;
          const neighbour = (X * n + Y) * n + Z;
          if (distance[offset + neighbour] <= next) continue;
          distance[offset + neighbour] = Math.min(254, next);
          queue[tail++] = neighbour;
        }
      }
    }
  }
}

/**
 * Writes outScore [15]: for the knee and the foot of each leg whose hips, neck, knee and foot
 * are candidates, the voxel distance to the stored motion ÷ (dilation + 1) (≥ 1 = outside the
 * range of motion); 0 elsewhere. `legLengths` [2]: the person's thigh + shin per leg, metres.
 */
export function legChainCue(positions: Float32Array, candidate: Uint8Array, legLengths: Float32Array, distance: Uint8Array, dilation: number, outScore: Float32Array): void {
  outScore.fill(0);
  if (candidate[SENSOR_INDEX.leftHip] !== 1 || candidate[SENSOR_INDEX.rightHip] !== 1 || candidate[SENSOR_INDEX.neck] !== 1) return;
  if (!pelvisFrame(positions, frame)) return;
  for (let side = 0; side < 2; side++) {
    const leg = LEGS[side];
    const length = legLengths[side];
    if (!(length > 0.1)) continue;
    if (candidate[leg.knee] === 1) {
      const cell = voxelOf(positions, leg.hip, leg.knee, length, leg.mirror, frame);
      outScore[leg.knee] = distance[cell] / (dilation + 1);
    }
    if (candidate[leg.foot] === 1) {
      const cell = voxelOf(positions, leg.hip, leg.foot, length, leg.mirror, frame);
      outScore[leg.foot] = distance[CELLS + cell] / (dilation + 1);
    }
  }
}
