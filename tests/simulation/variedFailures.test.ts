import { describe, expect, it } from 'vitest';
import { createRng } from '../../src/math/rng';
import { SENSOR_INDEX } from '../../src/skeleton/sensorJoints';
import { applyVariedEpisode, planVariedEpisodes, VARIED_FAMILIES, variedLegPose } from '../../src/simulation/failures/variedFailures';

/** A person standing 2.5 m from the sensor, mm (hips 90 mm apart, legs straight down). */
function standing(): Float64Array {
  const p = new Float64Array(45);
  const set = (joint: number, x: number, y: number) => p.set([x, y, 2500], joint * 3);
  set(SENSOR_INDEX.head, 0, 600);
  set(SENSOR_INDEX.neck, 0, 400);
  set(SENSOR_INDEX.torso, 0, 150);
  set(SENSOR_INDEX.leftHip, 90, -100);
  set(SENSOR_INDEX.rightHip, -90, -100);
  set(SENSOR_INDEX.leftKnee, 90, -520);
  set(SENSOR_INDEX.rightKnee, -90, -520);
  set(SENSOR_INDEX.leftFoot, 90, -920);
  set(SENSOR_INDEX.rightFoot, -90, -920);
  return p;
}

describe('variedFailures', () => {
  it('must plan the same episodes from the same seed (each held-out family reproducible)', () => {
    for (const family of VARIED_FAMILIES) {
      const a = planVariedEpisodes([family], createRng(7), 600, 30, [1, 2]);
      const b = planVariedEpisodes([family], createRng(7), 600, 30, [1, 2]);
      expect(a.length).toBeGreaterThan(3);
      expect(a).toEqual(b);
    }
  });

  it('must draw jumps of 1–5 frames and 150–400 mm', () => {
    const episodes = planVariedEpisodes(['jump'], createRng(3), 3000, 30, [0.4, 1.5]);
    for (const e of episodes) {
      expect(e.frames).toBeGreaterThanOrEqual(1);
      expect(e.frames).toBeLessThanOrEqual(5);
      const size = Math.hypot(...e.offsetMm);
      expect(size).toBeGreaterThanOrEqual(150);
      expect(size).toBeLessThanOrEqual(400);
    }
  });

  it('must throw a leg back and lift its foot off the floor, keeping the thigh and shin lengths', () => {
    const truth = standing();
    const knee = new Float64Array(3);
    const foot = new Float64Array(3);
    variedLegPose(truth, 'thrownBack', 'left', 50, 90, knee, foot);
    const hip = truth.subarray(SENSOR_INDEX.leftHip * 3, SENSOR_INDEX.leftHip * 3 + 3);
    expect(Math.hypot(knee[0] - hip[0], knee[1] - hip[1], knee[2] - hip[2])).toBeCloseTo(420, 3);
    expect(Math.hypot(foot[0] - knee[0], foot[1] - knee[1], foot[2] - knee[2])).toBeCloseTo(400, 3);
    // Facing the sensor (−z): behind is +z; the foot is well above the floor (y −920).
    expect(knee[2]).toBeGreaterThan(hip[2] + 100);
    expect(foot[1]).toBeGreaterThan(-920 + 200);
  });

  it('must change only the reported positions of the episode, not the truth', () => {
    const truth = standing();
    const reported = truth.slice();
    const [episode] = planVariedEpisodes(['lifted'], createRng(11), 300, 30, [1, 2]);
    applyVariedEpisode(episode, 5, truth, reported);
    expect(Array.from(truth)).toEqual(Array.from(standing()));
    const moved = Array.from({ length: 15 }, (_, j) => Math.hypot(reported[j * 3] - truth[j * 3], reported[j * 3 + 1] - truth[j * 3 + 1], reported[j * 3 + 2] - truth[j * 3 + 2]) > 1);
    for (let j = 0; j < 15; j++) {
      const foot = j === SENSOR_INDEX.leftFoot || j === SENSOR_INDEX.rightFoot;
      if (!foot) expect(moved[j], `joint ${j}`).toBe(false);
    }
    expect(moved.some((m) => m)).toBe(true);
  });
});
