import { describe, expect, it } from 'vitest';
import { JitterHistory } from '../../src/evaluation/JitterHistory';

describe('JitterHistory', () => {
  it('must give the third derivative of a cubic in m/s³', () => {
    // x(t) = 2 m/s³ · t³ for joint 0 (in mm), every other joint still: jerk 12 m/s³.
    const history = new JitterHistory();
    const fps = 30;
    const frame = new Float64Array(45);
    const results: number[] = [];
    for (let f = 0; f < 6; f++) {
      const t = f / fps;
      frame[0] = 2 * t * t * t * 1000;
      results.push(history.push(frame, fps));
    }
    expect(results.slice(0, 3)).toEqual([-1, -1, -1]);
    for (const value of results.slice(3)) expect(value).toBeCloseTo(12, 6);
    history.reset();
    expect(history.push(frame, fps)).toBe(-1);
  });
});
