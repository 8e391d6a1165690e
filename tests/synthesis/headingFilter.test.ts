import { describe, expect, it } from 'vitest';
import { BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { DatabaseFrames } from '../../src/synthesis/databaseFrames';
import { HEADING_CUTOFF, HeadingFilter, lowPassHeading } from '../../src/synthesis/headingFilter';
import { createCanonicalObservation, type CanonicalObservation } from '../../src/synthesis/toCanonical';
import { smallDatabase } from './synthesisTestKit';

const DT = 1 / 30;

/** An observation with only a heading: from the shoulders alone, or with the hips sensed too. */
function headingObservation(heading: number | null, hipsSensed = false): CanonicalObservation {
  const observation = createCanonicalObservation();
  observation.headingSensed = heading !== null;
  observation.heading = heading ?? 0;
  observation.boneSensed[BONE_INDEX.hips] = hipsSensed ? 1 : 0;
  return observation;
}

/** One step as the synthesizer runs it: the wanted heading, then the output turned to it. */
function step(filter: HeadingFilter, observation: CanonicalObservation): number {
  const wanted = filter.wanted(observation, 0, -1, DT);
  filter.follow(observation, wanted);
  return wanted;
}

describe('headingFilter', () => {
  const frames = new DatabaseFrames(smallDatabase());

  it('must low-pass a shoulder heading: a 90° step goes 1 − e^(−2π·fc·t) of the way in t', () => {
    const filter = new HeadingFilter(frames);
    expect(step(filter, headingObservation(0))).toBe(0);
    const target = Math.PI / 2;
    let heading = 0;
    const steps = 10;
    for (let i = 0; i < steps; i++) heading = step(filter, headingObservation(target));
    const t = steps * DT;
    expect(heading / target).toBeCloseTo(1 - Math.exp(-2 * Math.PI * HEADING_CUTOFF * t), 9);
    expect(heading).toBeLessThan(target);
  });

  it('must take the first shoulder heading at once, and again after a frame with none', () => {
    const filter = new HeadingFilter(frames);
    expect(step(filter, headingObservation(1.2))).toBe(1.2);
    step(filter, headingObservation(null));
    expect(step(filter, headingObservation(-0.7))).toBe(-0.7);
    filter.reset();
    expect(step(filter, headingObservation(0.4))).toBe(0.4);
  });

  it('must turn the short way round across ±180°', () => {
    const from = (170 * Math.PI) / 180;
    const to = (-170 * Math.PI) / 180;
    const next = lowPassHeading(from, to, HEADING_CUTOFF, DT);
    expect(next).toBeGreaterThan(from);
    expect(next - from).toBeLessThan((20 * Math.PI) / 180);
  });

  it('must take the heading of sensed hips as it is, and go on from the output when only the shoulders remain', () => {
    const filter = new HeadingFilter(frames);
    expect(filter.wanted(headingObservation(0.9, true), 0, -1, DT)).toBe(0.9);
    // The output ended up at 0.3 (inertialized); the shoulders then say 1.0.
    filter.follow(headingObservation(0.9, true), 0.3);
    expect(filter.outputHeading).toBe(0.3);
    expect(filter.wanted(headingObservation(1.0), 0, -1, DT)).toBe(lowPassHeading(0.3, 1.0, HEADING_CUTOFF, DT));
  });

  it('must keep the output heading with none sensed, turned on as the segment turns while it plays on', () => {
    const filter = new HeadingFilter(frames);
    filter.follow(headingObservation(null), 0.5);
    const unsensed = headingObservation(null);
    expect(filter.wanted(unsensed, 2, -1, DT)).toBe(0.5);
    const previous = 3;
    expect(filter.wanted(unsensed, 0.25, previous, DT)).toBeCloseTo(0.5 + 0.25 - frames.heading(previous), 12);
  });
});
