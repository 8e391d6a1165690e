import { describe, expect, it } from 'vitest';
import { buildTube, chainWeights, monotoneCubic, type TubeSpec } from '../../src/render/mannequinTube';

const spec: TubeSpec = {
  origin: [0.1, 1, 0],
  axis: [1, 0, 0],
  u: [0, 1, 0],
  stations: [
    { s: 0, ru: 0.05, rv: 0.04 },
    { s: 0.2, ru: 0.03, rv: 0.035, cv: 0.01 },
  ],
  radial: 12,
  rings: 8,
  capStart: 0.03,
  capEnd: 0.02,
  capRings: 3,
  exponent: 2.4,
  weights: (_p, s) => chainWeights(s, [
    { at: -Infinity, bone: 0, halfWidth: 0 },
    { at: 0.1, bone: 1, halfWidth: 0.02 },
  ]),
};

describe('buildTube', () => {
  it('must produce a closed surface whose triangles face outwards', () => {
    const mesh = buildTube(spec);
    // Every edge is shared by exactly two triangles, once in each direction.
    const edges = new Map<string, number>();
    for (let t = 0; t < mesh.indices.length; t += 3) {
      for (let k = 0; k < 3; k++) {
        const key = `${mesh.indices[t + k]}>${mesh.indices[t + ((k + 1) % 3)]}`;
        edges.set(key, (edges.get(key) ?? 0) + 1);
      }
    }
    for (const [key, count] of edges) {
      expect(count, key).toBe(1);
      const [a, b] = key.split('>');
      expect(edges.get(`${b}>${a}`), key).toBe(1);
    }
    // Positive signed volume: counter-clockwise seen from outside.
    const p = mesh.positions;
    let volume = 0;
    for (let t = 0; t < mesh.indices.length; t += 3) {
      const [a, b, c] = [mesh.indices[t] * 3, mesh.indices[t + 1] * 3, mesh.indices[t + 2] * 3];
      volume += (p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) - p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) + p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c])) / 6;
    }
    expect(volume).toBeGreaterThan(0);
  });

  it('must span the stations plus both caps along its axis', () => {
    const mesh = buildTube(spec);
    const xs = mesh.positions.filter((_, i) => i % 3 === 0);
    expect(Math.min(...xs)).toBeCloseTo(0.1 - 0.03, 6);
    expect(Math.max(...xs)).toBeCloseTo(0.1 + 0.2 + 0.02, 6);
    expect(mesh.weights.length).toBe(mesh.positions.length / 3);
  });
});

describe('monotoneCubic', () => {
  it('must pass through the stations and never overshoot between them', () => {
    const xs = [0, 1, 2, 3];
    const ys = [1, 3, 3, 0];
    xs.forEach((x, i) => expect(monotoneCubic(xs, ys, x)).toBeCloseTo(ys[i], 12));
    for (let x = 0; x <= 3; x += 0.01) {
      const y = monotoneCubic(xs, ys, x);
      expect(y).toBeLessThanOrEqual(3 + 1e-12);
      expect(y).toBeGreaterThanOrEqual(0 - 1e-12);
    }
  });
});

describe('chainWeights', () => {
  it('must hand the weight from parent to child smoothly across a joint', () => {
    const joints = [
      { at: -Infinity, bone: 7, halfWidth: 0 },
      { at: 0.5, bone: 8, halfWidth: 0.1 },
    ];
    expect(chainWeights(0.3, joints)).toEqual([[7, 1]]);
    expect(chainWeights(0.7, joints)).toEqual([[8, 1]]);
    const middle = chainWeights(0.5, joints);
    expect(middle).toEqual([
      [7, 0.5],
      [8, 0.5],
    ]);
  });
});
