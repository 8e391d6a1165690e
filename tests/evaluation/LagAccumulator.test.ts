import { describe, expect, it } from 'vitest';
import { LagAccumulator } from '../../src/evaluation/LagAccumulator';

/** A joint moving on a sine (period 1 s at 30 fps, 200 mm amplitude) along x; every joint the same. */
function sinePositions(frame: number): Float64Array {
  const positions = new Float64Array(45);
  for (let j = 0; j < 15; j++) positions[j * 3] = 200 * Math.sin((2 * Math.PI * frame) / 30);
  return positions;
}

describe('LagAccumulator', () => {
  it('must find the delay of an output that trails the truth, to a quarter frame', () => {
    for (const delay of [0, 1, 2.5]) {
      const lag = new LagAccumulator();
      const used = new Uint8Array(15).fill(1);
      for (let frame = 10; frame < 200; frame++) lag.addFrame(sinePositions(frame - delay), sinePositions(frame), used);
      expect(lag.lagFrames).toBe(delay);
    }
  });

  it('must count only the joints taken from the sensor, and no delay across an interruption', () => {
    const lag = new LagAccumulator();
    const used = new Uint8Array(15);
    used[3] = 1;
    for (let frame = 10; frame < 100; frame++) {
      const predicted = sinePositions(frame - 2);
      // The joints not taken are far off and would pull the delay anywhere.
      for (let j = 0; j < 15; j++) if (j !== 3) predicted[j * 3 + 1] = 5000 * Math.sin(frame);
      lag.addFrame(predicted, sinePositions(frame), used);
      if (frame % 20 === 0) lag.interrupt();
    }
    expect(lag.lagFrames).toBe(2);
    expect(new LagAccumulator().lagFrames).toBeNull();
  });
});
