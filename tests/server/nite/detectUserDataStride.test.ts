import { describe, expect, it } from 'vitest';
import { detectUserDataStride } from '../../../server/nite2/detectUserDataStride';

/** A NiteUserData array of `count` users laid out with `stride`, as an int32 reader. */
function userArray(count: number, stride: number): { read: (offset: number) => number; offsets: number[] } {
  const view = new DataView(new ArrayBuffer(count * stride));
  for (let user = 0; user < count; user++) {
    view.setInt32(user * stride + 40, 1, true); // state: VISIBLE
    for (let joint = 0; joint < 15; joint++) {
      const base = user * stride + 44 + joint * 40;
      view.setInt32(base, joint, true);
      view.setFloat32(base + 36, 0.5, true); // orientation confidence
    }
  }
  const offsets: number[] = [];
  return {
    offsets,
    read: (offset) => {
      offsets.push(offset);
      return view.getInt32(offset, true);
    },
  };
}

describe('detectUserDataStride', () => {
  it('must find 664 for a NiTE 2.2 array and 668 for a NiTE 2.3 array', () => {
    expect(detectUserDataStride(3, userArray(3, 664).read)).toBe(664);
    expect(detectUserDataStride(3, userArray(3, 668).read)).toBe(668);
  });

  it('must return null when neither stride fits', () => {
    expect(detectUserDataStride(2, userArray(2, 672).read)).toBeNull();
  });

  it('must return null when even the first user has no joint types 0..14', () => {
    const array = userArray(1, 664);
    expect(detectUserDataStride(1, (offset) => array.read(offset) + 1)).toBeNull();
  });

  it('must never read past the end of a 664-byte array, however many users', () => {
    const count = 20;
    const array = userArray(count, 664);
    expect(detectUserDataStride(count, array.read)).toBe(664);
    expect(Math.max(...array.offsets) + 4).toBeLessThanOrEqual(count * 664);
  });

  it('must read nothing without users', () => {
    const array = userArray(1, 664);
    expect(detectUserDataStride(0, array.read)).toBe(664);
    expect(array.offsets).toEqual([]);
  });
});
