import koffi from 'koffi';
import { NITE_JOINT_COUNT } from './niteConstants';

/**
 * koffi definitions of NiTE2's C structs (NiteCTypes.h), x86-64 layout. Byte offsets, checked
 * by tests/server/nite/niteStructs.test.ts against these definitions and by static_assert in
 * the mock library's C copy of the header (tests/server/nite/niteCTypes.h):
 *
 *   NiteSkeletonJoint (40)     jointType int @0, position {x,y,z float} @4,
 *                              positionConfidence float @16, orientation {x,y,z,w float} @20,
 *                              orientationConfidence float @36
 *   NiteSkeleton (604)         joints[15] @0, state int @600
 *   NiteUserData (664, 2.2)    id short @0, boundingBox {min,max} @4, centerOfMass @28,
 *                              state int (flags) @40, skeleton @44, poses[2] {type,state} @648
 *   NiteUserData (668, 2.3)    as 2.2 plus one int after the skeleton state; poses @652
 *   NiteUserTrackerFrame (88)  userCount int @0, pUser @8, userMap {pixels, width, height,
 *                              stride} @16, pDepthFrame @40, timestamp uint64 (µs) @48,
 *                              frameIndex int @56, floorConfidence float @60,
 *                              floor {point, normal} @64
 *
 * The structs are anonymous on purpose: koffi keeps named types in a process-wide registry,
 * and a second evaluation of this module (test isolation, hot reload) would fail on the
 * duplicate names.
 */

const NitePoint3f = koffi.struct({ x: 'float', y: 'float', z: 'float' });
const NiteQuaternion = koffi.struct({ x: 'float', y: 'float', z: 'float', w: 'float' });

/** One NiteSkeletonJoint (40 bytes). */
export const NiteSkeletonJoint = koffi.struct({
  jointType: 'int',
  position: NitePoint3f,
  positionConfidence: 'float',
  orientation: NiteQuaternion,
  orientationConfidence: 'float',
});

/** NiteSkeleton (604 bytes). */
export const NiteSkeleton = koffi.struct({
  joints: koffi.array(NiteSkeletonJoint, NITE_JOINT_COUNT),
  state: 'int',
});

const NiteBoundingBox = koffi.struct({ min: NitePoint3f, max: NitePoint3f });
const NitePoseData = koffi.struct({ type: 'int', state: 'int' });

/**
 * The part of NiteUserData that NiTE 2.2 and 2.3 share (bytes 0..647, through the skeleton
 * state). The binding decodes only this prefix, so it reads the same fields whatever the
 * stride, and never reads past a 2.2 record.
 */
export const NiteUserDataPrefix = koffi.struct({
  id: 'short',
  boundingBox: NiteBoundingBox,
  centerOfMass: NitePoint3f,
  state: 'int',
  skeleton: NiteSkeleton,
});

/** NiteUserData as the public NiTE 2.2 header declares it (664 bytes). */
export const NiteUserData22 = koffi.struct({
  id: 'short',
  boundingBox: NiteBoundingBox,
  centerOfMass: NitePoint3f,
  state: 'int',
  skeleton: NiteSkeleton,
  poses: koffi.array(NitePoseData, 2),
});

/** NiteUserData as the NiTE 2.3 headers declare it (668 bytes: one int after the skeleton). */
export const NiteUserData23 = koffi.struct({
  id: 'short',
  boundingBox: NiteBoundingBox,
  centerOfMass: NitePoint3f,
  state: 'int',
  skeleton: NiteSkeleton,
  reserved: 'int',
  poses: koffi.array(NitePoseData, 2),
});

const NiteUserMap = koffi.struct({ pixels: 'void *', width: 'int', height: 'int', stride: 'int' });
const NitePlane = koffi.struct({ point: NitePoint3f, normal: NitePoint3f });

/** NiteUserTrackerFrame (88 bytes). */
export const NiteUserTrackerFrame = koffi.struct({
  userCount: 'int',
  pUser: 'void *',
  userMap: NiteUserMap,
  pDepthFrame: 'void *',
  timestamp: 'uint64',
  frameIndex: 'int',
  floorConfidence: 'float',
  floor: NitePlane,
});

/** Byte offsets the stride detection reads directly (see the table above). */
export const NITE_LAYOUT = Object.freeze({
  userSkeletonOffset: 44,
  jointSize: 40,
  jointTypeOffset: 0,
  /** Bytes of a NiteUserData record the binding reads: the shared 2.2/2.3 prefix. */
  userPrefixSize: 648,
  /** Strides to try, in this order (see detectUserDataStride). */
  userDataStrides: [664, 668] as const,
});

/** Decoded NiteSkeletonJoint, as koffi returns it. Positions mm, NiTE's real-world space. */
export interface NiteJoint {
  jointType: number;
  position: { x: number; y: number; z: number };
  positionConfidence: number;
  orientation: { x: number; y: number; z: number; w: number };
  orientationConfidence: number;
}

/** Decoded NiteUserDataPrefix, as koffi returns it. */
export interface NiteUserRecord {
  id: number;
  /** NITE_USER_FLAG bits. */
  state: number;
  skeleton: { joints: NiteJoint[]; state: number };
}

/** Decoded NiteUserTrackerFrame header fields the source uses. */
export interface NiteFrameHeader {
  userCount: number;
  /** Address of the NiteUserData array (0n when there is none). */
  pUser: bigint | null;
  /** Microseconds, sensor clock; koffi gives a bigint above 2^53. */
  timestamp: number | bigint;
  frameIndex: number;
}
