import type { RecordingHeader } from '../recording/recordingTypes';
import { SENSOR_JOINTS } from '../skeleton/sensorJoints';
import { CROSSING_SPAN } from './crossingPath';
import type { PersonSettings } from './SimulatedPerson';
import type { SimulationSettings } from './simulateRecording';
import { NOISE_MODEL } from './sensorNoise';
import { DEFAULT_SENSOR_PROFILE, SENSOR_PROFILES } from './sensorProfiles';

const fixed = (value: number, digits: number): string => value.toFixed(digits);
const round = (value: number, digits: number): number => Number(value.toFixed(digits));

/**
 * The recording header for these settings: `source` in words, the same settings as data under
 * `simulator`. A NiTE2 recording names no profile (its header is what it was before profiles
 * existed); any other names it in `source` and in `simulator.profile`. A one-person header is
 * what it was before several people existed; with several, `source` describes each person and
 * `simulator` adds `people` (one entry per person, in placement order) and `cross`, its other
 * fields being the first person's.
 */
export function simulationHeader(settings: SimulationSettings): RecordingHeader {
  const { placement, proportions: body } = settings;
  const nite2 = settings.profile === DEFAULT_SENSOR_PROFILE;
  const tracker = nite2 ? SENSOR_PROFILES.nite2.tracker : `${SENSOR_PROFILES[settings.profile].tracker} (sensor profile ${settings.profile})`;
  const floorMm = -Math.round(placement.sensorHeightMetres * 1000);
  const group = settings.people.length > 1;
  const sensor = `sensor ${fixed(placement.sensorHeightMetres, 2)} m above the floor (floor y = ${floorMm} mm); `;
  const noise = `noise ×${settings.noiseScale}: σxy = ${NOISE_MODEL.lateralBaseMm} + ${NOISE_MODEL.lateralPerSquareMetreMm}·z² mm, depth ×${NOISE_MODEL.depthFactor}, τ ${NOISE_MODEL.correlationSeconds} s`;
  const source = group
    ? `simulated ${tracker} from motion capture: ${settings.people.length} people, scenario ${settings.scenario} (rate ${settings.rate}), seed ${settings.seed}; ` +
      settings.people.map((person, index) => `person ${index + 1} (id ${index + 1} at the start): ${describePerson(person, settings.fps, settings.frames)}; `).join('') +
      (settings.cross ? `persons 1 and 2 exchange places between ${fixed((CROSSING_SPAN.begin * (settings.frames - 1)) / settings.fps, 2)} and ${fixed((CROSSING_SPAN.end * (settings.frames - 1)) / settings.fps, 2)} s; ` : '') +
      `ids exchanged when people cross as the sensor sees them, the truth staying with its user entry; ` +
      sensor +
      noise
    : `simulated ${tracker} from motion capture: clip ${settings.clip} ${windowText(settings.startFrame, settings.frames, settings.fps)}, ` +
      `scenario ${settings.scenario} (rate ${settings.rate}), seed ${settings.seed}; ` +
      `person at ${fixed(placement.distanceMetres, 2)} m (x ${fixed(placement.lateralMetres, 2)} m), facing the sensor (heading ${fixed(settings.removedHeadingDegrees, 1)}° removed); ` +
      sensor +
      `body scale ${fixed(body.scale, 3)} (arms ${fixed(body.arms, 3)}, legs ${fixed(body.legs, 3)}, trunk ${fixed(body.trunk, 3)}); ` +
      noise;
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
        ...(group ? { people: settings.people.map(personData), cross: settings.cross } : {}),
      },
    },
  };
}

function windowText(startFrame: number, frames: number, fps: number): string {
  return `${fixed(startFrame / fps, 2)}–${fixed((startFrame + frames) / fps, 2)} s`;
}

/** One person of a group in words. */
function describePerson(person: PersonSettings, fps: number, frames: number): string {
  const { placement, proportions: body } = person;
  const x = person.crossToMetres === null ? fixed(placement.lateralMetres, 2) : `${fixed(placement.lateralMetres, 2)} → ${fixed(person.crossToMetres, 2)}`;
  return (
    `clip ${person.clip} ${windowText(person.startFrame, frames, fps)} at ${fixed(placement.distanceMetres, 2)} m (x ${x} m), heading ${fixed(person.removedHeadingDegrees, 1)}° removed, ` +
    `body scale ${fixed(body.scale, 3)} (arms ${fixed(body.arms, 3)}, legs ${fixed(body.legs, 3)}, trunk ${fixed(body.trunk, 3)})`
  );
}

/** One person of a group as header data. */
function personData(person: PersonSettings): Record<string, unknown> {
  const { placement, proportions: body } = person;
  return {
    clip: person.clip,
    startFrame: person.startFrame,
    distanceMetres: round(placement.distanceMetres, 4),
    lateralMetres: round(placement.lateralMetres, 4),
    ...(person.crossToMetres === null ? {} : { crossToMetres: round(person.crossToMetres, 4) }),
    bodyScale: round(body.scale, 4),
    armScale: round(body.arms, 4),
    legScale: round(body.legs, 4),
    trunkScale: round(body.trunk, 4),
  };
}
