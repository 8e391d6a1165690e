import { describe, expect, it } from 'vitest';
import { octahedralCell } from '../../src/math/octahedral';
import { gaussian, seededRandom } from './quaternionHelpers';

describe('octahedralCell', () => {
  it('must map every direction to a cell inside the grid, whatever its length', () => {
    const random = seededRandom(29);
    for (let i = 0; i < 2000; i++) {
      const [x, y, z] = [gaussian(random), gaussian(random), gaussian(random)];
      const cell = octahedralCell(x, y, z, 16);
      expect(cell).toBeGreaterThanOrEqual(0);
      expect(cell).toBeLessThan(256);
      expect(octahedralCell(3 * x, 3 * y, 3 * z, 16)).toBe(cell);
    }
    expect(octahedralCell(0, 0, 0, 16)).toBeGreaterThanOrEqual(0);
  });

  it('must put opposite poles in different cells and use every cell for uniform directions', () => {
    expect(octahedralCell(0, 1, 0, 16)).not.toBe(octahedralCell(0, -1, 0, 16));
    const random = seededRandom(31);
    const used = new Set<number>();
    for (let i = 0; i < 20000; i++) used.add(octahedralCell(gaussian(random), gaussian(random), gaussian(random), 16));
    expect(used.size).toBe(256);
  });
});
