import { describe, expect, it } from 'vitest';
import { boneOverlaySource, jointOverlaySource, OVERLAY_COLORS, OVERLAY_CSS_COLORS } from '../../src/app/overlayColors';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';

describe('overlay colours', () => {
  it('must map bone sources as in figure 3: sensor, replaced, never sensed', () => {
    expect(boneOverlaySource(SOURCE_SENSOR)).toBe('sensor');
    expect(boneOverlaySource(SOURCE_REPLACED)).toBe('replaced');
    expect(boneOverlaySource(SOURCE_NEVER_SENSED)).toBe('never');
    expect(boneOverlaySource(9)).toBe('never');
  });

  it('must colour received joints by reliability and hide joints that were not received', () => {
    expect(jointOverlaySource(1, true)).toBe('sensor');
    expect(jointOverlaySource(0, true)).toBe('replaced');
    expect(jointOverlaySource(1, false)).toBeNull();
    expect(jointOverlaySource(0, false)).toBeNull();
  });

  it('must use green, orange and blue-grey, the same in the scene and the legend', () => {
    const [sr, sg, sb] = OVERLAY_COLORS.sensor;
    expect(sg).toBeGreaterThan(sr);
    expect(sg).toBeGreaterThan(sb);
    const [rr, rg, rb] = OVERLAY_COLORS.replaced;
    expect(rr).toBeGreaterThan(rg);
    expect(rg).toBeGreaterThan(rb);
    const [nr, , nb] = OVERLAY_COLORS.never;
    expect(nb).toBeGreaterThan(nr);
    for (const source of ['sensor', 'replaced', 'never'] as const) {
      const css = OVERLAY_CSS_COLORS[source];
      const rgb = [1, 3, 5].map((i) => parseInt(css.slice(i, i + 2), 16) / 255);
      rgb.forEach((value, c) => expect(value).toBeCloseTo(OVERLAY_COLORS[source][c], 1));
    }
  });
});
