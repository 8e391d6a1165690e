import { Color, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { flatSurfaceColor, neutralToneMap } from '../../src/render/flatSurfaceColor';
import type { SceneLighting } from '../../src/render/sceneLighting';

const DARK: SceneLighting = { hemisphere: { sky: '#000000', ground: '#000000', intensity: 0 }, directional: [] };

describe('neutralToneMap', () => {
  it('must leave dark colours alone but for the toe offset, and compress bright ones below 1', () => {
    const dim = neutralToneMap(new Color(0.5, 0.4, 0.3));
    expect([dim.r, dim.g, dim.b].map((v) => Number(v.toFixed(6)))).toEqual([0.46, 0.36, 0.26]);
    const bright = neutralToneMap(new Color(4, 4, 4));
    expect(bright.r).toBeLessThan(1);
    expect(bright.r).toBeGreaterThan(0.9);
    expect(bright.g).toBeCloseTo(bright.r, 12);
  });
});

describe('flatSurfaceColor', () => {
  it('must add hemisphere and directional light as three.js Lambert shading does (albedo / π)', () => {
    const white: SceneLighting = {
      hemisphere: { sky: '#ffffff', ground: '#000000', intensity: Math.PI * 0.2 },
      directional: [{ name: 'sun', color: '#ffffff', intensity: Math.PI * 0.3, position: [0, 10, 0], target: [0, 0, 0], castShadow: false }],
    };
    // Facing up: the whole sky (0.2) and the sun straight on (0.3); below 0.76 the tone map only subtracts 0.04.
    const up = flatSurfaceColor('#ffffff', new Vector3(0, 1, 0), white);
    expect(up.r).toBeCloseTo(0.5 - 0.04, 6);
    // Facing sideways: half the sky, no sun.
    const side = flatSurfaceColor('#ffffff', new Vector3(1, 0, 0), white);
    expect(side.r).toBeCloseTo(0.1 - 0.04, 6);
  });

  it('must add the emissive colour, unlit', () => {
    const glow = flatSurfaceColor('#ffffff', new Vector3(0, 0, 1), DARK, '#ffffff', 0.5);
    expect(glow.r).toBeCloseTo(0.5 - 0.04, 6);
  });

  it('must ignore lights behind the surface', () => {
    const behind: SceneLighting = { ...DARK, directional: [{ name: 'rim', color: '#ffffff', intensity: 3, position: [0, 0, -5], target: [0, 0, 0], castShadow: false }] };
    expect(flatSurfaceColor('#ffffff', new Vector3(0, 0, 1), behind).getHex()).toBe(0);
  });
});
