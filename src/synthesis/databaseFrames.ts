import { BONE_COUNT, BONE_INDEX, BONE_PARENT } from '../skeleton/canonicalSkeleton';
import { decodeRotation, ROTATION_BYTES } from '../database/rotationCodec';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { headingOf, removeHeading } from '../math/heading';
import { multiplyQuaternionsFlat } from '../math/quaternionLog';

/**
 * Reading frames out of the segment database (no allocation): local rotations, body-space
 * rotations (world rotations with the hips' heading removed, the space of the segment means
 * and of the connection cost), root positions and foot contacts.
 */
export class DatabaseFrames {
  readonly database: SegmentDatabase;
  private readonly world = new Float32Array(BONE_COUNT * 4);

  constructor(database: SegmentDatabase) {
    this.database = database;
  }

  /** Local rotations of `frame` into out[offset .. offset + B×4]. */
  local(frame: number, out: Float32Array, offset = 0): void {
    const rotations = this.database.rotations;
    const base = frame * BONE_COUNT * ROTATION_BYTES;
    for (let b = 0; b < BONE_COUNT; b++) decodeRotation(rotations, base + b * ROTATION_BYTES, out, offset + b * 4);
  }

  /** Local rotation of one bone of `frame` into out[offset..+3]. */
  boneLocal(frame: number, bone: number, out: Float32Array | Float64Array, offset = 0): void {
    decodeRotation(this.database.rotations, (frame * BONE_COUNT + bone) * ROTATION_BYTES, out, offset);
  }

  /** Body-space rotations of `frame` into out[offset .. offset + B×4]. */
  bodySpace(frame: number, out: Float32Array, offset = 0): void {
    const world = this.world;
    this.local(frame, world, 0);
    for (let b = 1; b < BONE_COUNT; b++) multiplyQuaternionsFlat(world, BONE_PARENT[b] * 4, world, b * 4, world, b * 4);
    const heading = headingOf(world, BONE_INDEX.hips * 4);
    for (let b = 0; b < BONE_COUNT; b++) removeHeading(world, b * 4, heading, out, offset + b * 4);
  }

  /** Heading of the hips in `frame`, radians. */
  heading(frame: number): number {
    decodeRotation(this.database.rotations, frame * BONE_COUNT * ROTATION_BYTES, this.world, 0);
    return headingOf(this.world, 0);
  }

  /** Root position of `frame` in metres (x, z relative to its clip's start, y above the floor). */
  root(frame: number, out: Float32Array | Float64Array, offset = 0): void {
    const root = this.database.rootPositions;
    out[offset] = root[frame * 3] / 1000;
    out[offset + 1] = root[frame * 3 + 1] / 1000;
    out[offset + 2] = root[frame * 3 + 2] / 1000;
  }

  /** Foot contact bits of `frame` (1 left, 2 right). */
  contacts(frame: number): number {
    return this.database.contacts[frame];
  }
}
