import { describe, expect, it } from 'vitest';
import { FEATURE_COUNT, NeckTrajectory, rankByTrajectory, restNeckHeight, segmentTrajectoryFeatures, WINDOW_SECONDS } from '../../src/synthesis/neckTrajectory';
import { DatabaseFrames } from '../../src/synthesis/databaseFrames';
import { smallDatabase } from './synthesisTestKit';

describe('neckTrajectory', () => {
  it('must give a neck that walks forward its speed along the heading, whatever the heading', () => {
    const dt = 1 / 30;
    for (const heading of [0, Math.PI / 2, -2.5]) {
      const trajectory = new NeckTrajectory();
      const features = new Float32Array(FEATURE_COUNT);
      const neck = new Float64Array(3);
      const standing = restNeckHeight();
      for (let f = 0; f <= 30; f++) {
        // Forward at heading h is (sin h, cos h) in (x, z); 0.8 m/s.
        neck[0] = 0.8 * f * dt * Math.sin(heading);
        neck[1] = standing;
        neck[2] = -2 + 0.8 * f * dt * Math.cos(heading);
        trajectory.push(neck, 0, heading, 0, 1, standing, dt);
      }
      expect(trajectory.features(features)).toBe(true);
      expect(features[0]).toBeCloseTo(0.8, 5);
      expect(features[1]).toBeCloseTo(0, 5);
      expect(features[2]).toBeCloseTo(1, 5);
    }
  });

  it('must give a still, crouching neck no speed and its height as a fraction of standing, and nothing before the window is full', () => {
    const dt = 1 / 30;
    const trajectory = new NeckTrajectory();
    const features = new Float32Array(FEATURE_COUNT);
    const standing = restNeckHeight();
    const neck = [0.1, 0.2 + 0.6 * standing * 1.1, -2];
    trajectory.push(neck, 0, 0.3, 0.2, 1.1, standing, dt);
    expect(trajectory.features(features)).toBe(false);
    for (let f = 1; f < Math.ceil(WINDOW_SECONDS / dt) + 1; f++) trajectory.push(neck, 0, 0.3, 0.2, 1.1, standing, dt);
    expect(trajectory.features(features)).toBe(true);
    expect(Math.hypot(features[0], features[1])).toBeCloseTo(0, 6);
    expect(features[2]).toBeCloseTo(0.6, 5);
    trajectory.interrupt();
    expect(trajectory.features(features)).toBe(false);
  });

  it('must give every segment of the database its features and a positive spread for each (normalisation by hand)', () => {
    const database = smallDatabase();
    const { features, spread } = segmentTrajectoryFeatures(new DatabaseFrames(database));
    const segments = database.segmentRanges.length / 3;
    expect(features.length).toBe(segments * FEATURE_COUNT);
    for (let k = 0; k < FEATURE_COUNT; k++) {
      let mean = 0;
      for (let s = 0; s < segments; s++) mean += features[s * FEATURE_COUNT + k];
      mean /= segments;
      let variance = 0;
      for (let s = 0; s < segments; s++) variance += (features[s * FEATURE_COUNT + k] - mean) ** 2;
      expect(spread[k]).toBeCloseTo(Math.max(1e-3, Math.sqrt(variance / segments)), 5);
    }
    // Heights are fractions of the standing neck: the small database's clips stand.
    for (let s = 0; s < segments; s++) expect(features[s * FEATURE_COUNT + 2]).toBeGreaterThan(0.8);
  });
});

describe('rankByTrajectory', () => {
  it('must keep the candidates whose trajectory is nearest the query when rotations are alike, and order by rotation when features agree', () => {
    // Four segments, one feature group differing: forward speed 0, 1, 2, 3 m/s (spread 1).
    const features = Float32Array.from([0, 0, 1, 1, 0, 1, 2, 0, 1, 3, 0, 1]);
    const spread = Float32Array.from([1, 1, 1]);
    const candidates = Int32Array.from([0, 1, 2, 3]);
    const distances = Float64Array.from([1, 1, 1, 1]);
    const costs = new Float64Array(4);
    const kept = rankByTrajectory(candidates, distances, costs, 4, 2, features, spread, Float32Array.from([2.1, 0, 1]), 1);
    expect(kept).toBe(2);
    expect([candidates[0], candidates[1]]).toEqual([2, 3]);
    // The same features everywhere: the rotation distance decides.
    const same = Float32Array.from([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]);
    const ordered = Int32Array.from([0, 1, 2, 3]);
    const rotation = Float64Array.from([4, 1, 3, 2]);
    rankByTrajectory(ordered, rotation, costs, 4, 4, same, spread, Float32Array.from([0, 0, 1]), 1);
    expect(Array.from(ordered)).toEqual([1, 3, 2, 0]);
    expect(Array.from(rotation)).toEqual([1, 2, 3, 4]);
  });
});
