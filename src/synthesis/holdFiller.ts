import { BONE_COUNT, BONE_INDEX, BONE_PARENT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { SENSABLE_BONE } from '../skeleton/sensorMapping';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';
import { copyQuaternionsFlat, multiplyInverseFirstFlat, multiplyQuaternionsFlat } from '../math/quaternionLog';
import { SOURCE_NEVER_SENSED, SOURCE_REPLACED, SOURCE_SENSOR } from './boneSource';
import type { FillerProportions, PoseFiller } from './poseFiller';
import type { CanonicalObservation } from './toCanonical';

const ORIGIN: readonly number[] = [0, 0, 0];

/**
 * The simplest honest filler, for comparison and for running without the segment synthesis:
 * every reliable sensed bone takes the sensor's rotation; every other bone keeps the last local
 * rotation it had from the sensor (the rest pose before it was ever sensed). The root follows
 * the sensed hips; without them it is hung under the reliable neck, else it stays where it was.
 * No database, no blending. Allocates nothing per step.
 */
export class HoldFiller implements PoseFiller {
  readonly rotations = new Float32Array(BONE_COUNT * 4);
  readonly rootPosition = new Float32Array(3);
  readonly boneSource = new Uint8Array(BONE_COUNT);
  readonly segment = -1;
  private readonly world = new Float32Array(BONE_COUNT * 4);
  private readonly positions = new Float32Array(BONE_COUNT * 3);
  private readonly relative = new Float32Array(BONE_COUNT * 4);

  constructor() {
    this.reset();
  }

  configure(): void {
    // Nothing to configure: K, the half-life and privacy concern the segment synthesis.
  }

  reset(): void {
    this.rotations.fill(0);
    for (let b = 0; b < BONE_COUNT; b++) this.rotations[b * 4 + 3] = 1;
    // Standing in front of the sensor until something is seen (canonical z = −sensor z).
    this.rootPosition.set([0, 0, -2.5]);
  }

  step(observation: CanonicalObservation, reliableJoints: Uint8Array, proportions: FillerProportions): void {
    const sensed = observation.boneSensed;
    for (let b = 0; b < BONE_COUNT; b++) {
      const o = b * 4;
      const parent = BONE_PARENT[b];
      if (sensed[b] === 1) {
        // Local = (output world of the parent)⁻¹ · sensed world.
        if (parent < 0) copyQuaternionsFlat(observation.worldRotations, o, this.rotations, o, 1);
        else multiplyInverseFirstFlat(this.world, parent * 4, observation.worldRotations, o, this.rotations, o);
      }
      if (parent < 0) copyQuaternionsFlat(this.rotations, o, this.world, o, 1);
      else multiplyQuaternionsFlat(this.world, parent * 4, this.rotations, o, this.world, o);
      this.boneSource[b] = sensed[b] === 1 ? SOURCE_SENSOR : SENSABLE_BONE[b] === 1 ? SOURCE_REPLACED : SOURCE_NEVER_SENSED;
    }
    if (observation.rootSensed && sensed[BONE_INDEX.hips] === 1) {
      this.rootPosition.set(observation.rootPosition);
      return;
    }
    const neck = SENSOR_INDEX.neck;
    if (reliableJoints[neck] === 1) {
      // Where the neck sits above the root in the pose shown, subtracted from the sensed neck.
      forwardKinematics(this.rotations, ORIGIN, proportions.offsets, this.positions, this.relative);
      for (let c = 0; c < 3; c++) this.rootPosition[c] = observation.jointPositions[neck * 3 + c] - this.positions[BONE_INDEX.neck * 3 + c];
    }
  }
}
