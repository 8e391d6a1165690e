import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../../src/skeleton/canonicalSkeleton';
import { octahedralCell } from '../../../src/math/octahedral';
import { buildCoverageDistance, coverageCue, NO_COVERAGE } from '../../../src/synthesis/reliability/coverageCue';

describe('coverageCue', () => {
  it('must count cells to the nearest covered one, across the folded edge of the octahedral map', () => {
    const coverage = new Uint8Array(BONE_COUNT * 256);
    coverage[0 * 256 + 5 * 16 + 0] = 3; // bone 0: cell (row 5, column 0) on the map's edge
    const distance = buildCoverageDistance(coverage, 1);
    expect(distance[5 * 16 + 0]).toBe(0);
    expect(distance[5 * 16 + 1]).toBe(1);
    expect(distance[7 * 16 + 3]).toBe(3);
    // Across the edge at column 0 the map continues mirrored: row 15 − 5 = 10, column 0.
    expect(distance[10 * 16 + 0]).toBe(1);
    // A bone the database never moves has no constraint.
    expect(distance[1 * 256]).toBe(NO_COVERAGE);
    expect(buildCoverageDistance(coverage, 4)[5 * 16]).toBe(NO_COVERAGE);
  });

  it('must score a direction by its distance over (dilation + noise + 1)', () => {
    const coverage = new Uint8Array(BONE_COUNT * 256);
    const up = octahedralCell(0, 1, 0, 16);
    coverage[up] = 10;
    const distance = buildCoverageDistance(coverage, 1);
    const direction = new Float32Array(BONE_COUNT * 3);
    const valid = new Uint8Array(BONE_COUNT);
    valid[0] = 1;
    valid[1] = 1;
    direction.set([0, 1, 0], 0);
    direction.set([1, 0, 0], 3);
    const score = new Float32Array(BONE_COUNT);
    const cell = new Int16Array(BONE_COUNT);
    coverageCue(direction, valid, distance, 1, new Float32Array(BONE_COUNT), score, cell);
    expect(score[0]).toBe(0);
    expect(cell[0]).toBe(up);
    // Bone 1 has no coverage at all: no constraint.
    expect(score[1]).toBe(0);
    // Bone 1 covered only pointing up: sideways is far from it; noise cells soften the score.
    coverage[256 + up] = 1;
    const withBone1 = buildCoverageDistance(coverage, 1);
    coverageCue(direction, valid, withBone1, 1, new Float32Array(BONE_COUNT), score, cell);
    const strict = score[1];
    expect(strict).toBeGreaterThanOrEqual(1);
    coverageCue(direction, valid, withBone1, 1, new Float32Array(BONE_COUNT).fill(2), score, cell);
    expect(score[1]).toBeCloseTo((strict * 2) / 4, 5);
  });
});
