import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { bodyCentre } from '../../../src/synthesis/reliability/bodyMotion';

describe('bodyMotion', () => {
  it('must take the median of the core joints, unmoved by one jumping joint', () => {
    const positions = new Float32Array(45);
    for (const name of ['torso', 'neck', 'leftShoulder', 'rightShoulder', 'leftHip', 'rightHip'] as const) positions[SENSOR_INDEX[name] * 3] = 1;
    positions[SENSOR_INDEX.neck * 3] = 5;
    positions[SENSOR_INDEX.leftHand * 3] = 9;
    const out = new Float64Array(3);
    expect(bodyCentre(positions, new Uint8Array(15).fill(1), out)).toBe(6);
    expect(out[0]).toBe(1);
  });
});
