import { BONE_COUNT, BONE_INDEX } from '../skeleton/canonicalSkeleton';
import { headingOf, removeHeading, rotateFloorVector } from '../math/heading';
import type { CanonicalClip } from '../motion/bvhImport';
import { rootScaleOf, scaledBoneOffsets, scaledEndSites, type PersonVariation } from './personVariation';
import type { Rng } from '../math/rng';

/**
 * Where the simulated person stands relative to the sensor.
 *
 * The sensor looks along sensor +z from its origin, level (no tilt), `sensorHeightMetres`
 * above the floor, so the floor is the plane y = −sensorHeightMetres·1000 in sensor space
 * (about −800 to −1000 mm). The person faces the sensor at the start of the simulated window
 * (the clip's initial hips heading is removed; later turning is kept) and the mean hips
 * position over the window is at sensor x = lateralMetres, z = distanceMetres.
 */
export interface SensorPlacement {
  /** Mean hips distance from the sensor along sensor z, metres (1.5–3.5 when drawn). */
  readonly distanceMetres: number;
  /** Mean hips position along sensor x, metres (−0.2–0.2 when drawn). */
  readonly lateralMetres: number;
  /** Sensor height above the floor, metres (0.8–1.0 when drawn). */
  readonly sensorHeightMetres: number;
}

/** Range of distances a drawn placement uses, metres. */
export const DRAWN_DISTANCE_RANGE: readonly [number, number] = [1.5, 3.5];

/** Draws a placement (always three draws, in this order); `distanceMetres` overrides the drawn distance. */
export function chooseSensorPlacement(rng: Rng, distanceMetres?: number): SensorPlacement {
  const drawnDistance = rng.uniform(DRAWN_DISTANCE_RANGE[0], DRAWN_DISTANCE_RANGE[1]);
  const lateralMetres = rng.uniform(-0.2, 0.2);
  const sensorHeightMetres = rng.uniform(0.8, 1.0);
  return { distanceMetres: distanceMetres ?? drawnDistance, lateralMetres, sensorHeightMetres };
}

/**
 * A clip window placed in front of the sensor, still in canonical conventions (metres, y up,
 * the person's forward is canonical +z) but with the sensor at the origin: canonical z = −sensor z.
 * Layout: rootPositions [n×3] metres, rotations [n×B×4] local x,y,z,w (hips heading-corrected),
 * offsets [B×3] metres (the person's proportions), endSites [B×3] metres (the same person's bone
 * ends, for joints a sensor profile places part way along a bone).
 */
export interface PlacedClip {
  readonly frames: number;
  readonly fps: number;
  readonly rootPositions: Float64Array;
  readonly rotations: Float32Array;
  readonly offsets: Float32Array;
  readonly endSites: Float32Array;
  /** Scale for the sensor joint sites (head centre, palm), relative to the canonical skeleton. */
  readonly siteScale: number;
  /** The clip's hips heading at the start of the window that was removed, radians. */
  readonly removedHeading: number;
}

/** Frames over which the initial heading is averaged: single frames wobble with the gait. */
const HEADING_FRAMES = 15;

/**
 * Places `frameCount` frames of `clip` from `startFrame` in front of the sensor with the given
 * person's proportions. Does not modify the clip. Allocates the result.
 */
export function placeClip(clip: CanonicalClip, startFrame: number, frameCount: number, placement: SensorPlacement, proportions: PersonVariation): PlacedClip {
  const stride = BONE_COUNT * 4;
  const hips = BONE_INDEX.hips * 4;
  const rotations = clip.rotations.slice(startFrame * stride, (startFrame + frameCount) * stride);
  // Circular mean of the hips heading over the first half second of the window.
  let sumSin = 0;
  let sumCos = 0;
  for (let f = 0; f < Math.min(HEADING_FRAMES, frameCount); f++) {
    const heading = headingOf(rotations, f * stride + hips);
    sumSin += Math.sin(heading);
    sumCos += Math.cos(heading);
  }
  const removedHeading = Math.atan2(sumSin, sumCos);

  const rootScale = rootScaleOf(proportions);
  const rootPositions = new Float64Array(frameCount * 3);
  const floorVector = new Float64Array(2);
  const x0 = clip.rootPositions[startFrame * 3];
  const z0 = clip.rootPositions[startFrame * 3 + 2];
  let meanX = 0;
  let meanZ = 0;
  for (let f = 0; f < frameCount; f++) {
    removeHeading(rotations, f * stride + hips, removedHeading, rotations, f * stride + hips);
    const source = (startFrame + f) * 3;
    // Horizontal travel turned with the body and scaled with the legs; height scaled about the floor (y = 0).
    rotateFloorVector(clip.rootPositions[source] - x0, clip.rootPositions[source + 2] - z0, removedHeading, floorVector, 0);
    rootPositions[f * 3] = floorVector[0] * rootScale;
    rootPositions[f * 3 + 1] = clip.rootPositions[source + 1] * rootScale;
    rootPositions[f * 3 + 2] = floorVector[1] * rootScale;
    meanX += rootPositions[f * 3] / frameCount;
    meanZ += rootPositions[f * 3 + 2] / frameCount;
  }
  for (let f = 0; f < frameCount; f++) {
    rootPositions[f * 3] += placement.lateralMetres - meanX;
    rootPositions[f * 3 + 1] -= placement.sensorHeightMetres;
    // Canonical −z is away from the sensor (sensor z = −canonical z).
    rootPositions[f * 3 + 2] += -placement.distanceMetres - meanZ;
  }
  return {
    frames: frameCount,
    fps: clip.fps,
    rootPositions,
    rotations,
    offsets: scaledBoneOffsets(proportions),
    endSites: scaledEndSites(proportions),
    siteScale: proportions.scale,
    removedHeading,
  };
}
