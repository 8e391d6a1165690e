import type { SegmentDatabase } from '../database/SegmentDatabase';
import { BONE_COUNT, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { posedSensorJoints } from '../skeleton/restPose';
import { LOWER_BODY_JOINTS, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition } from '../skeleton/sensorSpace';
import { DatabaseFrames } from './databaseFrames';
import { clearSensorFrame, createSensorFrame, type SensorFrame } from './sensorFrame';
import { SynthesisPipeline } from './SynthesisPipeline';

/**
 * Frames of stored motion the worker runs through a throwaway pipeline while it waits for its
 * first real frame: JavaScript engines compile a function for speed only after it has run many
 * times, and a camera source at 1–2 frames a second would otherwise spend its first half
 * minute in the slow tiers (measured: 17 ms a frame and a 0.95 s round trip to the worker at
 * first, against 2–3 ms once warm). Half the frames have the lower body missing, so the
 * segment search and the filling run too.
 */
export const WARM_UP_FRAMES = 240;
/** Frames per step: the worker checks for real work between steps (a first frame waits at most one step, a few ms once past the first). */
export const WARM_UP_STEP = 10;

const LOWER = new Set<number>(LOWER_BODY_JOINTS.map((name) => SENSOR_INDEX[name]));

/** Runs the warm-up in steps; `run()` does one step and says whether more remain. */
export class PipelineWarmUp {
  private readonly database: SegmentDatabase;
  private readonly frames: DatabaseFrames;
  private pipeline: SynthesisPipeline | null = null;
  private readonly frame: SensorFrame = createSensorFrame();
  private readonly rotations = new Float32Array(BONE_COUNT * 4);
  private readonly root = new Float32Array(3);
  private readonly joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  private done = 0;

  constructor(database: SegmentDatabase) {
    this.database = database;
    this.frames = new DatabaseFrames(database);
  }

  /** Frames run so far. */
  get framesRun(): number {
    return this.done;
  }

  /** One step of WARM_UP_STEP frames; false once all WARM_UP_FRAMES have run (or the database is empty). */
  run(): boolean {
    const count = this.database.frames;
    if (count === 0 || this.done >= WARM_UP_FRAMES) {
      this.pipeline = null;
      return false;
    }
    this.pipeline ??= new SynthesisPipeline(this.database);
    const end = Math.min(WARM_UP_FRAMES, this.done + WARM_UP_STEP);
    for (; this.done < end; this.done++) {
      const index = this.done % count;
      this.frames.local(index, this.rotations);
      this.frames.root(index, this.root);
      // Two metres in front of the sensor.
      this.root[2] -= 2;
      posedSensorJoints(this.rotations, this.root, REST_OFFSETS, this.joints);
      clearSensorFrame(this.frame);
      const withoutLegs = this.done >= WARM_UP_FRAMES / 2;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        canonicalToSensorPosition(this.joints, j * 3, this.frame.positions, j * 3);
        this.frame.confidences[j] = withoutLegs && LOWER.has(j) ? 0 : 1;
      }
      this.pipeline.processFrame(this.frame, (this.done * 1000) / 30);
    }
    return this.done < WARM_UP_FRAMES;
  }
}
