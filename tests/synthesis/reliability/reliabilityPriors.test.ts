import { describe, expect, it } from 'vitest';
import { computeReliabilityPriors, reliabilityPriors } from '../../../src/synthesis/reliability/reliabilityPriors';
import { BONE_COUNT } from '../../../src/skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../../../src/skeleton/sensorJoints';
import { shippedDatabase } from './reliabilityTestKit';

describe('reliabilityPriors', () => {
  it('must find in the shipped database the priors its frames give', () => {
    const shipped = shippedDatabase();
    expect(shipped.meanLocal).toHaveLength(BONE_COUNT * 4);
    expect(shipped.jumpLimits).toHaveLength(SENSOR_JOINT_COUNT);
    const computed = computeReliabilityPriors(shipped);
    expect([...shipped.jumpLimits!]).toEqual([...computed.jumpLimits]);
    expect([...shipped.meanLocal!]).toEqual([...computed.meanLocal]);
    // Plausible values: a few centimetres per frame at 30 fps for every joint.
    for (const limit of computed.jumpLimits) expect(limit).toBeGreaterThan(0.005);
    for (const limit of computed.jumpLimits) expect(limit).toBeLessThan(0.3);
  });

  it('must use the stored priors as they are, and compute them for a database without them', () => {
    const shipped = shippedDatabase();
    const jumpLimits = new Float32Array(SENSOR_JOINT_COUNT).fill(0.123);
    const meanLocal = shipped.meanLocal!.slice();
    const stored = reliabilityPriors({ ...shipped, meanLocal, jumpLimits });
    expect(stored.jumpLimits).toBe(jumpLimits);
    expect(stored.meanLocal).toBe(meanLocal);
    const bare = { ...shipped, meanLocal: undefined, jumpLimits: undefined };
    const computed = reliabilityPriors(bare);
    expect([...computed.jumpLimits]).toEqual([...shipped.jumpLimits!]);
    expect(reliabilityPriors(bare)).toBe(computed);
  });
});
