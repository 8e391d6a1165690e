import { describe, expect, it } from 'vitest';
import { CONTROLS_FLOOR_MARGIN, frameCamera, REACH_PER_HEIGHT } from '../../src/render/cameraFraming';

/** Vertical angle under which the camera sees a height, degrees. */
function seenAngle(placement: ReturnType<typeof frameCamera>, y: number): number {
  const [, cy, cz] = placement.position;
  const [, ty] = placement.target;
  const toTarget = Math.atan2(ty - cy, cz);
  return ((Math.atan2(y - cy, cz) - toTarget) * 180) / Math.PI;
}

describe('frameCamera', () => {
  it('must keep the whole body, feet to head, inside the view for full framing', () => {
    const placement = frameCamera('full', 1.76, 16 / 9, 30);
    expect(seenAngle(placement, 1.76)).toBeLessThan(15);
    expect(seenAngle(placement, 0)).toBeGreaterThan(-15);
    expect(placement.position[2]).toBeGreaterThan(0); // in front of the avatar, which faces +z
  });

  it('must keep hands raised straight up in view, and the feet clear of the control bar, for full framing', () => {
    for (const aspect of [16 / 9, 4 / 3, 1]) {
      const placement = frameCamera('full', 1.76, aspect, 30);
      expect(seenAngle(placement, REACH_PER_HEIGHT * 1.76), `aspect ${aspect}`).toBeLessThan(15);
      // The bar covers about the bottom 10 % of the view (52 px of 540): the feet stand above it.
      expect(seenAngle(placement, 0)).toBeGreaterThan(-15 + 0.1 * 30);
      expect(seenAngle(placement, -CONTROLS_FLOOR_MARGIN * 1.76)).toBeGreaterThan(-15 - 1);
      // Without the controls the avatar is framed larger, its feet near the bottom.
      const bare = frameCamera('full', 1.76, aspect, 30, false);
      expect(bare.position[2]).toBeLessThan(placement.position[2]);
      expect(seenAngle(bare, 0)).toBeGreaterThan(-15);
      expect(seenAngle(bare, REACH_PER_HEIGHT * 1.76)).toBeLessThan(15);
    }
    expect(REACH_PER_HEIGHT).toBeGreaterThan(1.15);
    expect(REACH_PER_HEIGHT).toBeLessThan(1.3);
  });

  it('must frame head and chest, closer, for upper framing', () => {
    const full = frameCamera('full', 1.76, 16 / 9, 30);
    const upper = frameCamera('upper', 1.76, 16 / 9, 30);
    expect(upper.position[2]).toBeLessThan(full.position[2] / 2);
    expect(seenAngle(upper, 1.76)).toBeLessThan(15); // top of the head in view
    expect(seenAngle(upper, 1.3)).toBeGreaterThan(-15); // chest in view
    expect(seenAngle(upper, 1.0)).toBeLessThan(-15); // hips out of view
  });

  it('must step back for narrow views so the arms still fit', () => {
    const wide = frameCamera('full', 1.76, 16 / 9, 30);
    const portrait = frameCamera('full', 1.76, 9 / 16, 30);
    expect(portrait.position[2]).toBeGreaterThan(wide.position[2] * 1.2);
    // Half the T-pose's span (1.15 × the height) fits inside half the horizontal field of view.
    const halfWidthInView = portrait.position[2] * (9 / 16) * Math.tan((15 * Math.PI) / 180);
    expect(halfWidthInView).toBeGreaterThanOrEqual((1.15 / 2) * 1.76 - 1e-9);
  });

  it('must scale with the avatar height', () => {
    const small = frameCamera('full', 0.88, 1, 30);
    const large = frameCamera('full', 1.76, 1, 30);
    expect(large.position[2]).toBeCloseTo(small.position[2] * 2, 6);
    expect(large.target[1]).toBeCloseTo(small.target[1] * 2, 6);
  });

  it('must widen the view for several people standing apart, so that the farthest one is still inside', () => {
    for (const framing of ['full', 'upper'] as const) {
      const one = frameCamera(framing, 1.76, 16 / 9, 30);
      const spread = 1.2;
      const several = frameCamera(framing, 1.76, 16 / 9, 30, true, spread);
      expect(several.position[2]).toBeGreaterThan(one.position[2]);
      // Half the horizontal field of view at the avatars' distance covers the farthest person and their arm span.
      const halfFovX = Math.atan(Math.tan((15 * Math.PI) / 180) * (16 / 9));
      const seenHalfWidth = Math.tan(halfFovX) * several.position[2];
      expect(seenHalfWidth).toBeGreaterThanOrEqual(spread + (framing === 'full' ? 0.5 : 0.25) * 1.76 - 1e-6);
    }
    expect(frameCamera('full', 1.76, 16 / 9, 30, true, 0)).toEqual(frameCamera('full', 1.76, 16 / 9, 30));
  });
});
