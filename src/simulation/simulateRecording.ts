import type { CanonicalClip } from '../motion/bvhImport';
import type { RecordedFrame, RecordedJoint, RecordingHeader } from '../recording/recordingTypes';
import { PRIVACY_KEEP, SENSOR_JOINTS, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../skeleton/sensorMapping';
import { applyFailures, createOcclusionMemory } from './applyFailures';
import { choosePersonVariation, type PersonVariation } from './personVariation';
import type { FailureEpisode } from './failureEpisode';
import { labelCorruptJoints } from './labelCorruptJoints';
import { chooseSensorPlacement, placeClip, type SensorPlacement } from './placement';
import { planEpisodes } from './planEpisodes';
import { reorientMovedJoints } from './reorientMovedJoints';
import { createRng, deriveSeed, MAX_SEED } from '../math/rng';
import { isScenarioName, SCENARIO_NAMES, type ScenarioName } from './scenarios';
import { createSensorConfidence } from './sensorConfidence';
import { createSensorFrameState } from './sensorFrameState';
import { createSensorNoise, NOISE_MODEL } from './sensorNoise';
import { DEFAULT_SENSOR_PROFILE, isSensorProfileName, SENSOR_PROFILE_NAMES, SENSOR_PROFILES, type SensorProfileName } from './sensorProfiles';
import { SimulationError } from './SimulationError';
import { computeTruthPoses } from './truthPoses';

/** What to simulate. Only `scenario` and `seed` are required. */
export interface SimulationOptions {
  /** One of SCENARIO_NAMES (checked: a string from the CLI is fine). */
  scenario: string;
  /** One of SENSOR_PROFILE_NAMES: which tracker's joint definitions and confidences (default nite2; checked). */
  profile?: string;
  /** Unsigned 32-bit integer; the same seed and input give the same recording. */
  seed: number;
  /** Start of the window in the clip, seconds (default 0). */
  startSeconds?: number;
  /** Length of the window, seconds (default: to the end of the clip). */
  durationSeconds?: number;
  /** Mean hips distance from the sensor, metres, 0.5–5 (default: drawn from the seed, 1.5–3.5). */
  distanceMetres?: number;
  /** Write truth (positions and corrupt) into every frame (default true). */
  includeTruth?: boolean;
  /** Failure frequency factor, 0.05–10 (default 1). */
  rate?: number;
  /** Noise factor, ≥ 0 (default 1; 0 gives noise-free reports, for tests). */
  noiseScale?: number;
  /** Clip name for the header (default clip.name). */
  clipName?: string;
}

/** The settings a recording was made with (also written into the header). */
export interface SimulationSettings {
  readonly clip: string;
  readonly scenario: ScenarioName;
  readonly profile: SensorProfileName;
  readonly seed: number;
  readonly rate: number;
  readonly noiseScale: number;
  readonly fps: number;
  readonly startFrame: number;
  readonly frames: number;
  readonly placement: SensorPlacement;
  readonly proportions: PersonVariation;
  /** The clip's initial hips heading that was removed so the person faces the sensor, degrees. */
  readonly removedHeadingDegrees: number;
}

export interface SimulatedRecording {
  readonly header: RecordingHeader;
  readonly frames: RecordedFrame[];
  readonly settings: SimulationSettings;
  /** The failures applied (for tools and tests; never written into the recording). */
  readonly episodes: readonly FailureEpisode[];
}

/** Id of the one simulated user. */
const USER_ID = 1;

/**
 * Turns a canonical motion clip into what a Kinect-class sensor with NiTE2 (or the tracker of
 * another sensor profile) would report for it in the given scenario: placement, body size,
 * joint definitions, noise, failures, labels, confidences. Pure and deterministic
 * (seeded streams, no Math.random); does not modify the clip. Throws SimulationError for bad
 * options. Allocates the whole recording (clips are seconds to minutes long).
 */
export function simulateRecording(clip: CanonicalClip, options: SimulationOptions): SimulatedRecording {
  const { scenario, seed } = options;
  if (!isScenarioName(scenario)) throw new SimulationError('UNKNOWN_SCENARIO', `unknown scenario "${scenario}"; use one of ${SCENARIO_NAMES.join(', ')}`);
  const profileName = options.profile ?? DEFAULT_SENSOR_PROFILE;
  if (!isSensorProfileName(profileName)) throw new SimulationError('UNKNOWN_PROFILE', `unknown sensor profile "${profileName}"; use one of ${SENSOR_PROFILE_NAMES.join(', ')}`);
  const profile = SENSOR_PROFILES[profileName];
  if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) throw new SimulationError('BAD_SEED', `seed ${seed} is not a whole number in 0..${MAX_SEED}; give e.g. 7`);
  const rate = checkedNumber(options.rate ?? 1, 'rate', 0.05, 10);
  const noiseScale = checkedNumber(options.noiseScale ?? 1, 'noise scale', 0, 100);
  const distance = options.distanceMetres === undefined ? undefined : checkedNumber(options.distanceMetres, 'distance (metres)', 0.5, 5);
  const { startFrame, frames } = selectWindow(clip, options.startSeconds ?? 0, options.durationSeconds);
  const includeTruth = options.includeTruth ?? true;
  const fps = clip.fps;

  const proportions = choosePersonVariation(createRng(deriveSeed(seed, 'body')));
  const placement = chooseSensorPlacement(createRng(deriveSeed(seed, 'placement')), distance);
  const placed = placeClip(clip, startFrame, frames, placement, proportions);
  const truth = computeTruthPoses(placed, profile);
  const episodes = planEpisodes(scenario, createRng(deriveSeed(seed, `episodes:${scenario}`)), { fps, truth, rate });
  const noise = createSensorNoise(createRng(deriveSeed(seed, 'noise')), noiseScale, fps);
  // Its own stream: NiTE2 draws nothing from it, so adding profiles changed no NiTE2 recording.
  const confidence = createSensorConfidence(profile, createRng(deriveSeed(seed, 'confidence')), fps);

  const state = createSensorFrameState(fps);
  const memory = createOcclusionMemory();
  const recorded: RecordedFrame[] = [];
  for (let f = 0; f < frames; f++) {
    state.frame = f;
    state.truth.set(truth.positions.subarray(f * SENSOR_JOINT_COUNT * 3, (f + 1) * SENSOR_JOINT_COUNT * 3));
    noise.nextFrame(truth.positions, truth.orientations, f * SENSOR_JOINT_COUNT, state.nominalPositions, state.nominalOrientations);
    state.positions.set(state.nominalPositions);
    state.orientations.set(state.nominalOrientations);
    if (f === 0) {
      state.previousPositions.set(state.nominalPositions);
      state.previousOrientations.set(state.nominalOrientations);
    }
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      state.pc[j] = 1;
      state.qc[j] = profile.orientations && SENSOR_ORIENTATION_BONE[j] >= 0 ? 1 : 0;
    }
    applyFailures(episodes, state, memory);
    reorientMovedJoints(state);
    const corrupt = labelCorruptJoints(state);
    confidence.nextFrame(state);

    const joints: RecordedJoint[] = new Array(SENSOR_JOINT_COUNT);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (scenario === 'privacy' && PRIVACY_KEEP[j] === 0) {
        joints[j] = null;
        continue;
      }
      const p = state.positions;
      const q = state.orientations;
      joints[j] = [p[j * 3], p[j * 3 + 1], p[j * 3 + 2], state.pc[j], q[j * 4], q[j * 4 + 1], q[j * 4 + 2], q[j * 4 + 3], state.qc[j]];
    }
    const frame: RecordedFrame = { t: (f * 1000) / fps, frame: f, users: [{ id: USER_ID, state: 'tracked', joints }] };
    if (includeTruth) {
      const positions: [number, number, number][] = [];
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) positions.push([state.truth[j * 3], state.truth[j * 3 + 1], state.truth[j * 3 + 2]]);
      frame.users[0].truth = { positions, corrupt };
    }
    recorded.push(frame);
    state.previousPositions.set(state.positions);
    state.previousOrientations.set(state.orientations);
  }

  const settings: SimulationSettings = {
    clip: options.clipName ?? clip.name,
    scenario,
    profile: profileName,
    seed,
    rate,
    noiseScale,
    fps,
    startFrame,
    frames,
    placement,
    proportions,
    removedHeadingDegrees: (placed.removedHeading * 180) / Math.PI,
  };
  return { header: simulationHeader(settings), frames: recorded, settings, episodes };
}

function checkedNumber(value: number, what: string, min: number, max: number): number {
  if (!Number.isFinite(value) || value < min || value > max) throw new SimulationError('BAD_OPTION', `${what} ${value} is out of range; give a number from ${min} to ${max}`);
  return value;
}

/** Frames [startFrame, startFrame + frames) of the clip for a window in seconds. */
function selectWindow(clip: CanonicalClip, startSeconds: number, durationSeconds: number | undefined): { startFrame: number; frames: number } {
  const clipSeconds = (clip.frames / clip.fps).toFixed(2);
  if (!Number.isFinite(startSeconds) || startSeconds < 0) throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s is not a time in the clip; give 0 to ${clipSeconds} s`);
  const startFrame = Math.round(startSeconds * clip.fps);
  if (startFrame >= clip.frames - 1) throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s is at or past the end of the clip "${clip.name}" (${clipSeconds} s); give an earlier start`);
  if (durationSeconds === undefined) return { startFrame, frames: clip.frames - startFrame };
  if (!Number.isFinite(durationSeconds) || durationSeconds <= 0) throw new SimulationError('BAD_WINDOW', `duration ${durationSeconds} s is not a positive number of seconds`);
  const frames = Math.round(durationSeconds * clip.fps);
  if (frames < 2) throw new SimulationError('BAD_WINDOW', `duration ${durationSeconds} s is shorter than two frames; give at least ${(2 / clip.fps).toFixed(3)} s`);
  if (startFrame + frames > clip.frames) {
    const available = ((clip.frames - startFrame) / clip.fps).toFixed(2);
    throw new SimulationError('BAD_WINDOW', `start ${startSeconds} s + duration ${durationSeconds} s runs past the end of the clip "${clip.name}" (${clipSeconds} s); give a duration of at most ${available} s`);
  }
  return { startFrame, frames };
}

const fixed = (value: number, digits: number): string => value.toFixed(digits);

/**
 * The recording header for these settings: `source` in words, the same settings as data under
 * `simulator`. A NiTE2 recording names no profile (its header is what it was before profiles
 * existed); any other names it in `source` and in `simulator.profile`.
 */
export function simulationHeader(settings: SimulationSettings): RecordingHeader {
  const { placement, proportions: body } = settings;
  const nite2 = settings.profile === DEFAULT_SENSOR_PROFILE;
  const tracker = nite2 ? SENSOR_PROFILES.nite2.tracker : `${SENSOR_PROFILES[settings.profile].tracker} (sensor profile ${settings.profile})`;
  const startSeconds = settings.startFrame / settings.fps;
  const endSeconds = (settings.startFrame + settings.frames) / settings.fps;
  const floorMm = -Math.round(placement.sensorHeightMetres * 1000);
  const source =
    `simulated ${tracker} from motion capture: clip ${settings.clip} ${fixed(startSeconds, 2)}–${fixed(endSeconds, 2)} s, ` +
    `scenario ${settings.scenario} (rate ${settings.rate}), seed ${settings.seed}; ` +
    `person at ${fixed(placement.distanceMetres, 2)} m (x ${fixed(placement.lateralMetres, 2)} m), facing the sensor (heading ${fixed(settings.removedHeadingDegrees, 1)}° removed); ` +
    `sensor ${fixed(placement.sensorHeightMetres, 2)} m above the floor (floor y = ${floorMm} mm); ` +
    `body scale ${fixed(body.scale, 3)} (arms ${fixed(body.arms, 3)}, legs ${fixed(body.legs, 3)}, trunk ${fixed(body.trunk, 3)}); ` +
    `noise ×${settings.noiseScale}: σxy = ${NOISE_MODEL.lateralBaseMm} + ${NOISE_MODEL.lateralPerSquareMetreMm}·z² mm, depth ×${NOISE_MODEL.depthFactor}, τ ${NOISE_MODEL.correlationSeconds} s`;
  const round = (value: number, digits: number): number => Number(value.toFixed(digits));
  return {
    format: 'skeleton-recording',
    version: 1,
    fps: settings.fps,
    units: 'mm',
    joints: SENSOR_JOINTS,
    source,
    extra: {
      simulator: {
        clip: settings.clip,
        ...(nite2 ? {} : { profile: settings.profile }),
        scenario: settings.scenario,
        seed: settings.seed,
        rate: settings.rate,
        noiseScale: settings.noiseScale,
        startFrame: settings.startFrame,
        frames: settings.frames,
        distanceMetres: round(placement.distanceMetres, 4),
        lateralMetres: round(placement.lateralMetres, 4),
        sensorHeightMetres: round(placement.sensorHeightMetres, 4),
        floorYmm: floorMm,
        bodyScale: round(body.scale, 4),
        armScale: round(body.arms, 4),
        legScale: round(body.legs, 4),
        trunkScale: round(body.trunk, 4),
      },
    },
  };
}
