import type { CanonicalClip } from '../motion/bvhImport';
import { createRng, deriveSeed, MAX_SEED } from '../math/rng';
import type { RecordedFrame, RecordingHeader } from '../recording/recordingTypes';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { markHiddenJoints } from './bodyOcclusion';
import { selectClipWindows } from './clipWindows';
import type { FailureEpisode } from './failureEpisode';
import type { HiddenStretch } from './failures/applyBodyOcclusion';
import { chooseGroupLayout, MAX_PEOPLE } from './groupLayout';
import type { PersonVariation } from './personVariation';
import { chooseSensorPlacement, type SensorPlacement } from './placement';
import { isScenarioName, SCENARIO_NAMES, type ScenarioName } from './scenarios';
import { DEFAULT_SENSOR_PROFILE, isSensorProfileName, SENSOR_PROFILE_NAMES, SENSOR_PROFILES, type SensorProfileName } from './sensorProfiles';
import { SimulatedPerson, type PersonSettings } from './SimulatedPerson';
import { simulationHeader } from './simulationHeader';
import { SimulationError } from './SimulationError';
import { createTrackerIds, type IdSwap, type TrackerIds } from './trackerIds';

/** What to simulate. Only `scenario` and `seed` are required. */
export interface SimulationOptions {
  /** One of SCENARIO_NAMES (checked: a string from the CLI is fine). */
  scenario: string;
  /** One of SENSOR_PROFILE_NAMES: which tracker's joint definitions and confidences (default nite2; checked). */
  profile?: string;
  /** Unsigned 32-bit integer; the same seed and input give the same recording. */
  seed: number;
  /** Start of the window in the clip, seconds (default 0; the same in every clip). */
  startSeconds?: number;
  /** Length of the window, seconds (default: to the end of the clip; with several people, as long as every window fits). */
  durationSeconds?: number;
  /** Mean hips distance from the sensor, metres, 0.5–5 (default: drawn from the seed, 1.5–3.5); the first person's with several. */
  distanceMetres?: number;
  /** Write truth (positions and corrupt) into every frame (default true). */
  includeTruth?: boolean;
  /** Failure frequency factor, 0.05–10 (default 1). */
  rate?: number;
  /** Noise factor, ≥ 0 (default 1; 0 gives noise-free reports, for tests). */
  noiseScale?: number;
  /** Name of the first clip for the header (default its clip.name; further clips go by their clip.name). */
  clipName?: string;
  /** How many people, 1–MAX_PEOPLE (default 1); person p plays clip p mod the number of clips. */
  people?: number;
  /** The first two people exchange places over the take (needs people ≥ 2; default false). */
  cross?: boolean;
}

/** The settings a recording was made with (also written into the header). Clip, window, placement and body: the first person's. */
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
  /** Every person, in placement order (the first is the one above). */
  readonly people: readonly PersonSettings[];
  readonly cross: boolean;
}

/** What happened to one person (for tools and tests; never written into the recording). */
export interface SimulatedPersonRecord {
  readonly settings: PersonSettings;
  /** The failures of the scenario applied to this person. */
  readonly episodes: readonly FailureEpisode[];
  /** The stretches in which other people's bodies hid joints of this person. */
  readonly hidden: readonly HiddenStretch[];
  /** Frames in which this person had at least one joint listed as corrupt. */
  readonly corruptFrames: number;
}

export interface SimulatedRecording {
  readonly header: RecordingHeader;
  readonly frames: RecordedFrame[];
  readonly settings: SimulationSettings;
  /** The failures applied to the first person (for tools and tests; never written into the recording). */
  readonly episodes: readonly FailureEpisode[];
  /** Every person, in placement order; person p starts as user id p + 1. */
  readonly people: readonly SimulatedPersonRecord[];
  /** The id exchanges of people who crossed, in frame order (people as indices into `people`). */
  readonly idSwaps: readonly IdSwap[];
}

/**
 * Turns motion clips into what a Kinect-class sensor with NiTE2 (or the tracker of another
 * sensor profile) would report for them in the given scenario: placement, body size, joint
 * definitions, noise, failures, labels, confidences. One clip and one person by default; with
 * `people` > 1 the people stand side by side at different depths (groupLayout.ts), person p
 * plays clip p mod clips.length (clipWindows.ts), the nearer bodies hide joints of the people
 * behind them (bodyOcclusion.ts) and ids are exchanged when people cross (trackerIds.ts); `cross`
 * makes the first two exchange places. Pure and deterministic (seeded streams, no
 * Math.random); does not modify the clips. Throws SimulationError for bad options. Allocates
 * the whole recording (clips are seconds to minutes long).
 */
export function simulateRecording(clipOrClips: CanonicalClip | readonly CanonicalClip[], options: SimulationOptions): SimulatedRecording {
  const { scenario, seed } = options;
  if (!isScenarioName(scenario)) throw new SimulationError('UNKNOWN_SCENARIO', `unknown scenario "${scenario}"; use one of ${SCENARIO_NAMES.join(', ')}`);
  const profileName = options.profile ?? DEFAULT_SENSOR_PROFILE;
  if (!isSensorProfileName(profileName)) throw new SimulationError('UNKNOWN_PROFILE', `unknown sensor profile "${profileName}"; use one of ${SENSOR_PROFILE_NAMES.join(', ')}`);
  const profile = SENSOR_PROFILES[profileName];
  if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) throw new SimulationError('BAD_SEED', `seed ${seed} is not a whole number in 0..${MAX_SEED}; give e.g. 7`);
  const rate = checkedNumber(options.rate ?? 1, 'rate', 0.05, 10);
  const noiseScale = checkedNumber(options.noiseScale ?? 1, 'noise scale', 0, 100);
  const distance = options.distanceMetres === undefined ? undefined : checkedNumber(options.distanceMetres, 'distance (metres)', 0.5, 5);
  const clips: readonly CanonicalClip[] = isClipList(clipOrClips) ? clipOrClips : [clipOrClips];
  const people = checkedPeople(options.people ?? 1, clips);
  const cross = options.cross ?? false;
  if (cross && people < 2) throw new SimulationError('BAD_OPTION', 'crossing needs at least two people; give --people 2 or more');
  const windows = selectClipWindows(clips, people, options.startSeconds ?? 0, options.durationSeconds);
  const { frames } = windows;
  const includeTruth = options.includeTruth ?? true;
  const fps = clips[0].fps;

  const firstPlacement = chooseSensorPlacement(createRng(deriveSeed(seed, 'placement')), distance);
  const placements = chooseGroupLayout(createRng(deriveSeed(seed, 'layout')), firstPlacement, people);
  const persons = placements.map(
    (placement, index) =>
      new SimulatedPerson({
        index,
        clip: clips[windows.clips[index]],
        clipName: windows.clips[index] === 0 ? (options.clipName ?? clips[0].name) : clips[windows.clips[index]].name,
        startFrame: windows.startFrames[index],
        frames,
        placement,
        crossToMetres: cross && index < 2 ? placements[1 - index].lateralMetres : null,
        scenario,
        profile,
        seed,
        rate,
        noiseScale,
        includeTruth,
      }),
  );

  const crowd = people > 1 ? createCrowd(persons) : null;
  const recorded: RecordedFrame[] = [];
  for (let f = 0; f < frames; f++) {
    for (const person of persons) person.beginFrame(f);
    crowd?.hideAndTrack(f);
    const users = persons.map((person, index) => person.finishFrame(crowd === null ? FIRST_ID : crowd.ids.ids[index]));
    users.sort((a, b) => a.id - b.id);
    recorded.push({ t: (f * 1000) / fps, frame: f, users });
  }

  const first = persons[0].settings;
  const settings: SimulationSettings = {
    clip: first.clip,
    scenario,
    profile: profileName,
    seed,
    rate,
    noiseScale,
    fps,
    startFrame: first.startFrame,
    frames,
    placement: first.placement,
    proportions: first.proportions,
    removedHeadingDegrees: first.removedHeadingDegrees,
    people: persons.map((person) => person.settings),
    cross,
  };
  return {
    header: simulationHeader(settings),
    frames: recorded,
    settings,
    episodes: persons[0].episodes,
    people: persons.map((person) => ({ settings: person.settings, episodes: person.episodes, hidden: person.hiddenStretches, corruptFrames: person.corruptFrames })),
    idSwaps: crowd === null ? [] : crowd.ids.swaps,
  };
}

/** Id of the first person (of the only one, when alone). */
const FIRST_ID = 1;

function isClipList(clips: CanonicalClip | readonly CanonicalClip[]): clips is readonly CanonicalClip[] {
  return Array.isArray(clips);
}

function checkedPeople(people: number, clips: readonly CanonicalClip[]): number {
  if (!Number.isInteger(people) || people < 1 || people > MAX_PEOPLE) throw new SimulationError('BAD_OPTION', `${people} people is out of range; give a whole number from 1 to ${MAX_PEOPLE}`);
  if (clips.length === 0) throw new SimulationError('BAD_OPTION', 'no clip given; give at least one --bvh');
  if (clips.length > people) throw new SimulationError('BAD_OPTION', `${clips.length} clips for ${people} ${people === 1 ? 'person' : 'people'}; give --people ${clips.length}, or fewer --bvh`);
  const other = clips.find((clip) => clip.fps !== clips[0].fps);
  if (other !== undefined) throw new SimulationError('BAD_OPTION', `clip "${other.name}" is at ${other.fps} fps, clip "${clips[0].name}" at ${clips[0].fps} fps; give clips of one frame rate`);
  return people;
}

/**
 * What people in one room do to each other, frame by frame: the joints a nearer body hides
 * (from the true poses of this frame) and the ids, which swap when people cross.
 */
function createCrowd(persons: readonly SimulatedPerson[]): { ids: TrackerIds; hideAndTrack(frame: number): void } {
  const ids = createTrackerIds(persons.length);
  const hidden = new Uint8Array(SENSOR_JOINT_COUNT);
  const bearings = new Float64Array(persons.length);
  const stride = SENSOR_JOINT_COUNT * 3;
  const torso = SENSOR_INDEX.torso * 3;
  return {
    ids,
    hideAndTrack(frame) {
      const offset = frame * stride;
      persons.forEach((person, index) => {
        hidden.fill(0);
        const occluders: number[] = [];
        persons.forEach((other, otherIndex) => {
          if (otherIndex !== index && markHiddenJoints(person.truth.positions, offset, other.truth.positions, offset, hidden) > 0) occluders.push(otherIndex);
        });
        person.hideJoints(hidden, occluders);
        const p = person.truth.positions;
        bearings[index] = p[offset + torso] / p[offset + torso + 2];
      });
      ids.update(frame, bearings);
    },
  };
}

function checkedNumber(value: number, what: string, min: number, max: number): number {
  if (!Number.isFinite(value) || value < min || value > max) throw new SimulationError('BAD_OPTION', `${what} ${value} is out of range; give a number from ${min} to ${max}`);
  return value;
}
