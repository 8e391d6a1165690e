import { describe, expect, it } from 'vitest';
import { InputJitterHistory } from '../../src/evaluation/InputJitterHistory';

describe('InputJitterHistory', () => {
  it('must difference only the joints present in four consecutive frames', () => {
    const history = new InputJitterHistory();
    const positions = new Float64Array(45);
    const usable = new Uint8Array(15).fill(1);
    const sums: number[] = [];
    const counts: number[] = [];
    for (let f = 0; f < 6; f++) {
      positions[0] = f ** 3; // joint 0: third difference 6 mm
      usable[2] = f === 4 ? 0 : 1;
      sums.push(history.push(positions, usable, 30));
      counts.push(history.lastCount);
    }
    // 6 mm · 30³ / 1000 = 162 m/s³ for joint 0, 0 for the others.
    expect(sums.slice(3)).toEqual([162, 162, 162].map((value) => expect.closeTo(value, 6)));
    expect(counts).toEqual([0, 0, 0, 15, 14, 14]);
    history.reset();
    expect(history.push(positions, usable, 30)).toBe(0);
    expect(history.lastCount).toBe(0);
  });
});
