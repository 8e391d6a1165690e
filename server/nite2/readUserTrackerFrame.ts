import koffi from 'koffi';
import { SourceError } from '../sources/SkeletonSource';
import { detectUserDataStride } from './detectUserDataStride';
import { NiteUserDataPrefix, NiteUserTrackerFrame, type NiteFrameHeader, type NiteUserRecord } from './niteStructs';

/**
 * More users than any NiTE2 release tracks (its limit is in the low tens): a larger
 * userCount means the frame is not laid out as we believe, and reading on would walk off
 * the array.
 */
export const MAX_NITE_USERS = 64;

/** One NiteUserTrackerFrame copied out of NiTE's memory, so the frame can be released at once. */
export interface NiteFrame {
  /** Sensor clock, microseconds. */
  timestamp: bigint;
  frameIndex: number;
  /** Byte stride of the NiteUserData array this frame used (664 or 668); null without users. */
  stride: number | null;
  users: NiteUserRecord[];
}

/**
 * Decodes the NiteUserTrackerFrame at `framePointer` (as returned by niteReadUserTrackerFrame,
 * not yet released) and its NiteUserData array, detecting the array's stride for this frame.
 * Allocates the returned objects. Throws SourceError NITE_LAYOUT_UNKNOWN when the memory does
 * not look like either known layout; nothing is read beyond the records it checked.
 */
export function readUserTrackerFrame(framePointer: bigint): NiteFrame {
  const header = koffi.decode(framePointer, NiteUserTrackerFrame) as NiteFrameHeader;
  const { userCount, frameIndex } = header;
  if (!Number.isInteger(userCount) || userCount < 0 || userCount > MAX_NITE_USERS) {
    throw new SourceError(
      'NITE_LAYOUT_UNKNOWN',
      `NiteUserTrackerFrame ${frameIndex}: userCount ${userCount} is outside 0..${MAX_NITE_USERS}; ` +
        'this libNiTE2.so does not use the frame layout the binding knows (see docs/nite2.md).',
    );
  }
  const timestamp = BigInt(header.timestamp);
  if (userCount === 0) return { timestamp, frameIndex, stride: null, users: [] };

  const usersPointer = header.pUser;
  if (usersPointer === null || usersPointer === 0n) {
    throw new SourceError(
      'NITE_LAYOUT_UNKNOWN',
      `NiteUserTrackerFrame ${frameIndex}: ${userCount} users but pUser is NULL; ` +
        'this libNiTE2.so does not use the frame layout the binding knows (see docs/nite2.md).',
    );
  }
  const stride = detectUserDataStride(userCount, (offset) => koffi.decode(usersPointer, offset, 'int') as number);
  if (stride === null) {
    throw new SourceError(
      'NITE_LAYOUT_UNKNOWN',
      `NiteUserTrackerFrame ${frameIndex}: with ${userCount} users, joints[j].jointType is not j at a ` +
        'NiteUserData stride of 664 bytes (NiTE 2.2 header) nor 668 bytes (NiTE 2.3 headers); ' +
        'this libNiTE2.so uses a struct layout the binding does not know (see docs/nite2.md).',
    );
  }
  const users: NiteUserRecord[] = [];
  for (let user = 0; user < userCount; user++) {
    users.push(koffi.decode(usersPointer, user * stride, NiteUserDataPrefix) as NiteUserRecord);
  }
  return { timestamp, frameIndex, stride, users };
}
