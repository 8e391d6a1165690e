import { describe, expect, it } from 'vitest';
import { boneOverlaySource, jointOverlaySource, OVERLAY_COLORS, OVERLAY_CSS_COLORS, OVERLAY_LABELS, PRIVACY_WITHHELD_BONE, type OverlaySource } from '../../src/app/overlayColors';
import { BONE_INDEX, CANONICAL_BONES } from '../../src/skeleton/canonicalSkeleton';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';

const SOURCES: readonly OverlaySource[] = ['sensor', 'replaced', 'never', 'withheld'];

describe('overlay colours', () => {
  it('must map bone sources as in figure 3: sensor, replaced, never sensed', () => {
    const arm = BONE_INDEX.leftLowerArm;
    expect(boneOverlaySource(SOURCE_SENSOR, arm, false)).toBe('sensor');
    expect(boneOverlaySource(SOURCE_REPLACED, arm, false)).toBe('replaced');
    expect(boneOverlaySource(SOURCE_NEVER_SENSED, arm, false)).toBe('never');
    expect(boneOverlaySource(9, arm, false)).toBe('never');
  });

  it('must draw replaced torso and leg bones as not sent while privacy is on, and arms as before', () => {
    for (const bone of ['hips', 'spine', 'chest', 'upperChest', 'leftUpperLeg', 'leftLowerLeg', 'rightUpperLeg', 'rightLowerLeg'] as const) {
      expect(boneOverlaySource(SOURCE_REPLACED, BONE_INDEX[bone], true), bone).toBe('withheld');
      expect(boneOverlaySource(SOURCE_REPLACED, BONE_INDEX[bone], false), bone).toBe('replaced');
    }
    // Head and arms still leave the sensor's computer: unreliable is unreliable.
    for (const bone of ['head', 'neck', 'leftShoulder', 'leftUpperArm', 'rightLowerArm', 'rightHand'] as const) {
      expect(boneOverlaySource(SOURCE_REPLACED, BONE_INDEX[bone], true), bone).toBe('replaced');
    }
    // Feet and toes are never sensed, privacy or not.
    expect(boneOverlaySource(SOURCE_NEVER_SENSED, BONE_INDEX.leftFoot, true)).toBe('never');
    expect(boneOverlaySource(SOURCE_SENSOR, BONE_INDEX.leftUpperLeg, true)).toBe('sensor');
    expect(CANONICAL_BONES.filter((_, b) => PRIVACY_WITHHELD_BONE[b] === 1)).toEqual(['hips', 'spine', 'chest', 'upperChest', 'leftUpperLeg', 'leftLowerLeg', 'rightUpperLeg', 'rightLowerLeg']);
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
    for (const source of SOURCES) {
      const css = OVERLAY_CSS_COLORS[source];
      const rgb = [1, 3, 5].map((i) => parseInt(css.slice(i, i + 2), 16) / 255);
      rgb.forEach((value, c) => expect(value).toBeCloseTo(OVERLAY_COLORS[source][c], 1));
    }
  });

  it('must give every class its own colour, far enough apart to tell on screen', () => {
    for (const a of SOURCES) {
      for (const b of SOURCES) {
        if (a === b) continue;
        const distance = Math.hypot(...OVERLAY_COLORS[a].map((c, i) => (c - OVERLAY_COLORS[b][i]) * 255));
        expect(distance, `${a} vs ${b}`).toBeGreaterThan(100);
      }
    }
    expect(OVERLAY_LABELS.withheld).toBe('not sent: privacy');
  });
});
