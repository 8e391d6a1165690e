import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { SegmentSearch } from '../../src/synthesis/segmentSearch';
import { smallDatabase } from './synthesisTestKit';
import { smallContent } from '../database/smallDatabase';
import { tileSegmentDatabase } from '../../src/database/tileSegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';

function rotationDistance(query: Float32Array, means: Float32Array, segment: number, mask: Uint8Array, weights: Float32Array): number {
  let sum = 0;
  for (let b = 0; b < BONE_COUNT; b++) {
    if (!mask[b]) continue;
    const m = (segment * BONE_COUNT + b) * 4;
    const dot = query[b * 4] * means[m] + query[b * 4 + 1] * means[m + 1] + query[b * 4 + 2] * means[m + 2] + query[b * 4 + 3] * means[m + 3];
    sum += weights[b] * (1 - Math.abs(dot));
  }
  return sum;
}

/** Every segment's decoded mean, in segment order [segments × B × 4]. */
function meansOf(search: SegmentSearch): Float32Array {
  const means = new Float32Array(search.segments * BONE_COUNT * 4);
  for (let s = 0; s < search.segments; s++) search.segmentMean(s, means, s * BONE_COUNT * 4);
  return means;
}

function randomQuery(search: SegmentSearch, seed: number): Float32Array {
  const means = meansOf(search);
  // A mean of some segment, perturbed and with random signs (q and −q are one rotation).
  let state = seed;
  const random = () => ((state = (state * 1103515245 + 12345) % 2147483648) / 2147483648);
  const segment = Math.floor(random() * search.segments);
  const query = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) {
    const sign = random() < 0.5 ? -1 : 1;
    let norm = 0;
    for (let c = 0; c < 4; c++) {
      query[b * 4 + c] = sign * (means[(segment * BONE_COUNT + b) * 4 + c] + (random() - 0.5) * 0.2);
      norm += query[b * 4 + c] ** 2;
    }
    for (let c = 0; c < 4; c++) query[b * 4 + c] /= Math.sqrt(norm);
  }
  return query;
}

describe('SegmentSearch', () => {
  const database = smallDatabase();
  const search = new SegmentSearch(database);
  const means = meansOf(search);

  it('must have more than one bounding box to skip in the test database', () => {
    expect(database.segments).toBeGreaterThan(16);
  });

  it('must return the truly nearest segments, nearest first, for random queries, masks and K', () => {
    for (let trial = 0; trial < 60; trial++) {
      const query = randomQuery(search, trial + 1);
      const mask = Uint8Array.from({ length: BONE_COUNT }, (_, b) => ((b * 7 + trial) % 3 === 0 ? 1 : 0));
      const weights = Float32Array.from({ length: BONE_COUNT }, (_, b) => 0.5 + ((b + trial) % 4) * 0.25);
      const k = 1 + (trial % 6);
      const segments = new Int32Array(k);
      const distances = new Float64Array(k);
      const found = search.nearest(query, mask, weights, k, segments, distances);
      const brute = Array.from({ length: search.segments }, (_, s) => ({ s, d: rotationDistance(query, means, s, mask, weights) })).sort((a, b) => a.d - b.d);
      expect(found).toBe(k);
      for (let i = 0; i < k; i++) {
        expect(distances[i]).toBeCloseTo(brute[i].d, 9);
        expect(rotationDistance(query, means, segments[i], mask, weights)).toBeCloseTo(brute[i].d, 9);
      }
    }
  });

  it('must find the same distances as brute force through the tree on a larger database', () => {
    const large = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(smallContent(), 30 * 220))));
    expect(large.segments).toBeGreaterThan(4 * 64);
    const largeMeans = meansOf(large);
    for (let trial = 0; trial < 20; trial++) {
      const query = randomQuery(large, 500 + trial);
      const mask = Uint8Array.from({ length: BONE_COUNT }, (_, b) => ((b + trial) % 2 === 0 ? 1 : 0));
      const weights = new Float32Array(BONE_COUNT).fill(1);
      const segments = new Int32Array(5);
      const distances = new Float64Array(5);
      large.nearest(query, mask, weights, 5, segments, distances);
      const brute = Array.from({ length: large.segments }, (_, s) => rotationDistance(query, largeMeans, s, mask, weights)).sort((a, b) => a - b);
      for (let i = 0; i < 5; i++) expect(distances[i]).toBeCloseTo(brute[i], 9);
    }
  });

  it('must visit a small part of a database of many copies, whose copies share leaves', () => {
    const copies = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(smallContent(), 30 * 2000))));
    expect(copies.segments).toBeGreaterThan(50 * database.segments);
    const mask = new Uint8Array(BONE_COUNT).fill(1);
    const weights = new Float32Array(BONE_COUNT).fill(1);
    let visited = 0;
    for (let trial = 0; trial < 20; trial++) {
      copies.nearest(randomQuery(copies, 900 + trial), mask, weights, 5, new Int32Array(5), new Float64Array(5));
      visited += copies.visited;
    }
    expect(visited / 20).toBeLessThan(copies.segments / 10);
  });

  it('must return every segment, once, when K exceeds the database, and cope with identical means', () => {
    const copies = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(tileSegmentDatabase(smallContent(), 30 * 60))));
    const k = copies.segments + 5;
    const segments = new Int32Array(k);
    const found = copies.nearest(randomQuery(copies, 3), new Uint8Array(BONE_COUNT).fill(1), new Float32Array(BONE_COUNT).fill(1), k, segments, new Float64Array(k));
    expect(found).toBe(copies.segments);
    expect(new Set(segments.subarray(0, found)).size).toBe(copies.segments);
  });

  it('must treat q and −q as the same rotation', () => {
    const query = randomQuery(search, 99);
    const negated = query.map((v) => -v);
    const mask = new Uint8Array(BONE_COUNT).fill(1);
    const weights = new Float32Array(BONE_COUNT).fill(1);
    const a = new Int32Array(3), b = new Int32Array(3);
    const da = new Float64Array(3), db = new Float64Array(3);
    search.nearest(query, mask, weights, 3, a, da);
    search.nearest(negated, mask, weights, 3, b, db);
    expect(Array.from(b)).toEqual(Array.from(a));
  });

  it('must not modify its query', () => {
    const query = randomQuery(search, 7);
    const copy = query.slice();
    search.nearest(query, new Uint8Array(BONE_COUNT).fill(1), new Float32Array(BONE_COUNT).fill(1), 4, new Int32Array(4), new Float64Array(4));
    expect(query).toEqual(copy);
  });
});
