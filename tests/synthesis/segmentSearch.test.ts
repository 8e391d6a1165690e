import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { LEAF_SEGMENTS, SegmentSearch } from '../../src/synthesis/segmentSearch';
import { smallDatabase } from './synthesisTestKit';
import { randomUnitQuaternion, seededRandom } from '../math/quaternionHelpers';
import { smallContent } from '../database/smallDatabase';
import { tileSegmentDatabase } from '../../src/database/tileSegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { varySegmentDatabase } from '../../src/database/varySegmentDatabase';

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

/** A random rotation per bone, with random signs: a pose near no stored segment. */
function randomRotations(random: () => number): Float32Array {
  const query = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) query.set(randomUnitQuaternion(random), b * 4);
  return query;
}

describe('SegmentSearch', () => {
  const database = smallDatabase();
  const search = new SegmentSearch(database);
  const means = meansOf(search);

  // Segments all different (varied copies of the small clips), many leaves deep.
  const varied = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(varySegmentDatabase(smallContent(), 30_000, 4).content)));
  const variedMeans = meansOf(varied);

  it('must have many leaves to skip in the varied test database', () => {
    expect(varied.segments).toBeGreaterThan(8 * LEAF_SEGMENTS);
    expect(varied.treeNodes).toBeGreaterThan(15);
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

  it('must return exactly the brute-force nearest segments of a database whose segments all differ', () => {
    const random = seededRandom(21);
    let fewest = Infinity;
    for (let trial = 0; trial < 60; trial++) {
      // Queries near a stored mean, and (every third) a random pose far from all of them.
      const query = trial % 3 === 2 ? randomRotations(random) : randomQuery(varied, 1000 + trial);
      const mask = Uint8Array.from({ length: BONE_COUNT }, (_, b) => (trial % 4 === 0 || random() < 0.7 ? 1 : 0));
      const weights = Float32Array.from({ length: BONE_COUNT }, () => (trial % 2 === 0 ? 1 : 0.25 + random()));
      const k = 1 + (trial % 12);
      const segments = new Int32Array(k);
      const distances = new Float64Array(k);
      const found = varied.nearest(query, mask, weights, k, segments, distances);
      fewest = Math.min(fewest, varied.visited);
      const brute = Array.from({ length: varied.segments }, (_, s) => ({ s, d: rotationDistance(query, variedMeans, s, mask, weights) })).sort((a, b) => a.d - b.d || a.s - b.s);
      expect(found).toBe(k);
      for (let i = 0; i < k; i++) {
        expect(distances[i]).toBeCloseTo(brute[i].d, 9);
        expect(rotationDistance(query, variedMeans, segments[i], mask, weights)).toBeCloseTo(distances[i], 9);
        if (i > 0) expect(distances[i]).toBeGreaterThanOrEqual(distances[i - 1]);
      }
      // The same segments as brute force wherever the distances are not tied.
      const gap = (i: number) => Math.min(i > 0 ? brute[i].d - brute[i - 1].d : Infinity, i + 1 < brute.length ? brute[i + 1].d - brute[i].d : Infinity);
      for (let i = 0; i < k; i++) if (gap(i) > 1e-9) expect(segments[i]).toBe(brute[i].s);
    }
    // The tree was used: some searches skipped whole leaves.
    expect(fewest).toBeLessThan(varied.segments / 2);
  });

  it('must find a segment first when the query is its own mean, where rounding puts |q · m| just above 1', () => {
    const mask = new Uint8Array(BONE_COUNT).fill(1);
    const weights = new Float32Array(BONE_COUNT).fill(1);
    const query = new Float32Array(BONE_COUNT * 4);
    for (let trial = 0; trial < 20; trial++) {
      const segment = (trial * 131) % varied.segments;
      varied.segmentMean(segment, query);
      const segments = new Int32Array(4);
      const distances = new Float64Array(4);
      varied.nearest(query, mask, weights, 4, segments, distances);
      const brute = Array.from({ length: varied.segments }, (_, s) => rotationDistance(query, variedMeans, s, mask, weights)).sort((a, b) => a - b);
      expect(segments[0]).toBe(segment);
      for (let i = 0; i < 4; i++) expect(distances[i]).toBeCloseTo(brute[i], 9);
    }
  });

  it('must find every segment when K exceeds a varied database, nearest first', () => {
    const k = 64;
    const small = new SegmentSearch(readSegmentDatabase(writeSegmentDatabase(varySegmentDatabase(smallContent(), 600, 9).content)));
    expect(small.segments).toBeLessThan(k);
    const segments = new Int32Array(k);
    const distances = new Float64Array(k);
    const found = small.nearest(randomQuery(small, 5), new Uint8Array(BONE_COUNT).fill(1), new Float32Array(BONE_COUNT).fill(1), k, segments, distances);
    expect(found).toBe(small.segments);
    expect(new Set(segments.subarray(0, found)).size).toBe(found);
    for (let i = 1; i < found; i++) expect(distances[i]).toBeGreaterThanOrEqual(distances[i - 1]);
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
    // A visit reads whole leaves (up to LEAF_SEGMENTS segments): a few of them, not the database.
    expect(visited / 20).toBeLessThan(copies.segments / 5);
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
