import { NITE_JOINT_COUNT } from './niteConstants';
import { NITE_LAYOUT } from './niteStructs';

/** Reads the little-endian int32 at `byteOffset` from the start of the NiteUserData array. */
export type ReadInt32 = (byteOffset: number) => number;

/**
 * Finds the byte stride of the NiteUserData array of one frame: 664 (public NiTE 2.2 header)
 * or 668 (NiTE 2.3 headers, one more int after the skeleton state). A stride fits when, for
 * every user k, joints[j].jointType (at k·stride + 44 + 40·j) equals j for all 15 joints.
 * Returns null when no known stride fits: the library's layout is not one we know.
 *
 * Why this cannot pick the wrong stride in practice: with a wrong stride, user k ≥ 1's
 * "jointType" words land on other fields (user flags, the previous joint's orientation
 * confidence, whose float bits are never the small integers 1..14).
 *
 * Strides are tried smallest first and each check stops at the first mismatch, so when the
 * array really is 664 bytes per user we never read past its end (trying 668 first would read up
 * to byte 668·(n−1) + 608, beyond 664·n once n > 15).
 * With one user every stride reads the same record (user 0 is at offset 0), so the first
 * stride whose check passes is returned; the decoded values do not depend on it. With no users
 * nothing is read and 664 is returned.
 */
export function detectUserDataStride(userCount: number, readInt32: ReadInt32): number | null {
  for (const stride of NITE_LAYOUT.userDataStrides) {
    if (strideFits(stride, userCount, readInt32)) return stride;
  }
  return null;
}

function strideFits(stride: number, userCount: number, readInt32: ReadInt32): boolean {
  for (let user = 0; user < userCount; user++) {
    const skeleton = user * stride + NITE_LAYOUT.userSkeletonOffset;
    for (let joint = 0; joint < NITE_JOINT_COUNT; joint++) {
      if (readInt32(skeleton + joint * NITE_LAYOUT.jointSize + NITE_LAYOUT.jointTypeOffset) !== joint) return false;
    }
  }
  return true;
}
