import koffi from 'koffi';
import { describe, expect, it } from 'vitest';
import {
  NITE_LAYOUT,
  NiteSkeleton,
  NiteSkeletonJoint,
  NiteUserData22,
  NiteUserData23,
  NiteUserDataPrefix,
  NiteUserTrackerFrame,
} from '../../../server/nite2/niteStructs';

// The x86-64 layouts of /work/shared/notes (NiteCTypes.h); mockNite2.c static_asserts the same.
describe('niteStructs', () => {
  it('must give NiteSkeletonJoint 40 bytes with the documented offsets', () => {
    expect(koffi.sizeof(NiteSkeletonJoint)).toBe(40);
    expect(koffi.offsetof(NiteSkeletonJoint, 'position')).toBe(4);
    expect(koffi.offsetof(NiteSkeletonJoint, 'positionConfidence')).toBe(16);
    expect(koffi.offsetof(NiteSkeletonJoint, 'orientation')).toBe(20);
    expect(koffi.offsetof(NiteSkeletonJoint, 'orientationConfidence')).toBe(36);
  });

  it('must give NiteSkeleton 604 bytes with the state at 600', () => {
    expect(koffi.sizeof(NiteSkeleton)).toBe(604);
    expect(koffi.offsetof(NiteSkeleton, 'state')).toBe(600);
  });

  it('must give NiteUserData 664 bytes (2.2) and 668 bytes (2.3) sharing a 648-byte prefix', () => {
    expect(koffi.sizeof(NiteUserData22)).toBe(664);
    expect(koffi.sizeof(NiteUserData23)).toBe(668);
    expect(koffi.offsetof(NiteUserData22, 'state')).toBe(40);
    expect(koffi.offsetof(NiteUserData22, 'skeleton')).toBe(NITE_LAYOUT.userSkeletonOffset);
    expect(koffi.offsetof(NiteUserData22, 'poses')).toBe(648);
    expect(koffi.offsetof(NiteUserData23, 'poses')).toBe(652);
    expect(koffi.sizeof(NiteUserDataPrefix)).toBe(NITE_LAYOUT.userPrefixSize);
    expect(NITE_LAYOUT.userDataStrides).toEqual([664, 668]);
  });

  it('must give NiteUserTrackerFrame 88 bytes with the documented offsets', () => {
    expect(koffi.sizeof(NiteUserTrackerFrame)).toBe(88);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'pUser')).toBe(8);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'userMap')).toBe(16);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'pDepthFrame')).toBe(40);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'timestamp')).toBe(48);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'frameIndex')).toBe(56);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'floorConfidence')).toBe(60);
    expect(koffi.offsetof(NiteUserTrackerFrame, 'floor')).toBe(64);
  });
});
