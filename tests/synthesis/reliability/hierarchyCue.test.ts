import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX, SENSOR_PARENT } from '../../../src/skeleton/sensorJoints';
import { EDGE_COUNT, EDGE_JOINTS } from '../../../src/synthesis/reliability/boneLengthCue';
import { hierarchyCue, SENSOR_DEPTH, SENSOR_TREE_ORDER } from '../../../src/synthesis/reliability/hierarchyCue';

const J = SENSOR_INDEX;
const parentEdge = Int8Array.from({ length: 15 }, (_, joint) => {
  const parent = SENSOR_PARENT[joint];
  for (let e = 0; e < EDGE_COUNT; e++) {
    const a = EDGE_JOINTS[e * 2];
    const b = EDGE_JOINTS[e * 2 + 1];
    if ((a === joint && b === parent) || (a === parent && b === joint)) return e;
  }
  return -1;
});

describe('hierarchyCue', () => {
  it('must order the joints parents first from the torso', () => {
    expect(SENSOR_TREE_ORDER[0]).toBe(J.torso);
    expect(SENSOR_DEPTH[J.leftHand]).toBe(4);
    for (let k = 1; k < 15; k++) expect(SENSOR_DEPTH[SENSOR_TREE_ORDER[k]]).toBeGreaterThanOrEqual(SENSOR_DEPTH[SENSOR_TREE_ORDER[k - 1]]);
  });

  it('must fail the hand of a misplaced elbow when the forearm kept its length', () => {
    const placement = new Float32Array(15);
    placement[J.rightElbow] = 1.6;
    const lengths = new Float32Array(EDGE_COUNT);
    const candidate = new Uint8Array(15).fill(1);
    const out = new Float32Array(15);
    hierarchyCue(placement, parentEdge, lengths, candidate, out);
    expect(out[J.rightHand]).toBeCloseTo(1.6, 6);
    expect(out[J.leftHand]).toBe(0);
  });

  it('must spare the hand when the broken forearm is explained by the elbow', () => {
    const placement = new Float32Array(15);
    placement[J.rightElbow] = 1.6;
    const lengths = new Float32Array(EDGE_COUNT);
    lengths[parentEdge[J.rightHand]] = 2;
    const out = new Float32Array(15);
    hierarchyCue(placement, parentEdge, lengths, new Uint8Array(15).fill(1), out);
    expect(out[J.rightHand]).toBe(0);
  });
});
