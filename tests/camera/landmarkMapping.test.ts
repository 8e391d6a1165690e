import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { type CameraModel, DEFAULT_DISTANCE_MM, estimateDistance, LANDMARK, LANDMARK_COUNT, LandmarkMapper, mapLandmarks, type PoseLandmark, VisibilityHysteresis } from '../../src/camera/landmarkMapping';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { SENSOR_INDEX } from '../../src/skeleton/sensorJoints';
import { createSensorFrame, sensorFrameFromUser } from '../../src/synthesis/sensorFrame';
import { SynthesisPipeline } from '../../src/synthesis/SynthesisPipeline';

const CAMERA: CameraModel = { horizontalFovDegrees: 60, aspect: 16 / 9 };

/**
 * A person facing the camera, built in code: world landmarks in MediaPipe's convention (metres,
 * origin between the hips, x to the image's right, y down, z towards the camera negative), and
 * the image landmarks a pinhole camera at `distance` metres sees, `dx` metres to the side,
 * aimed at `aimY` (MediaPipe's y, metres from the hips: 0.13 the middle of the body, -0.5 the face).
 */
function person(distance: number, dx = 0, visibility = 0.99, aimY = 0.13): { image: PoseLandmark[]; world: PoseLandmark[] } {
  const world: PoseLandmark[] = Array.from({ length: LANDMARK_COUNT }, () => ({ x: 0, y: 0, z: 0, visibility }));
  const set = (index: number, x: number, y: number, z = 0) => (world[index] = { x, y, z, visibility });
  // The person's left is the image's right (larger x) for someone facing the camera.
  set(LANDMARK.nose, 0, -0.62, -0.1);
  set(LANDMARK.leftEar, 0.07, -0.6);
  set(LANDMARK.rightEar, -0.07, -0.6);
  set(LANDMARK.leftShoulder, 0.19, -0.48);
  set(LANDMARK.rightShoulder, -0.19, -0.48);
  set(LANDMARK.leftElbow, 0.24, -0.2);
  set(LANDMARK.rightElbow, -0.24, -0.2);
  set(LANDMARK.leftWrist, 0.26, 0.05, -0.05);
  set(LANDMARK.rightWrist, -0.26, 0.05, -0.05);
  set(LANDMARK.leftHip, 0.1, 0);
  set(LANDMARK.rightHip, -0.1, 0);
  set(LANDMARK.leftKnee, 0.1, 0.45);
  set(LANDMARK.rightKnee, -0.1, 0.45);
  set(LANDMARK.leftAnkle, 0.1, 0.88);
  set(LANDMARK.rightAnkle, -0.1, 0.88);
  const tanH = Math.tan((CAMERA.horizontalFovDegrees * Math.PI) / 360);
  const tanV = tanH / CAMERA.aspect;
  const image = world.map((w) => ({ x: 0.5 + (w.x + dx) / distance / (2 * tanH), y: 0.5 + (w.y - aimY) / distance / (2 * tanV), z: w.z, visibility }));
  return { image, world };
}

describe('landmark mapping', () => {
  it('must estimate the camera distance from how large the body looks', () => {
    for (const metres of [0.8, 1.5, 3]) {
      const { image, world } = person(metres);
      expect(estimateDistance(image, world, CAMERA)).toBeCloseTo(metres * 1000, -1);
    }
    const { image, world } = person(1.5, 0, 0.1);
    expect(estimateDistance(image, world, CAMERA)).toBeNull();
  });

  it('must place the 15 joints in sensor space: mm, y up, the person’s own left at larger x, at the estimated distance', () => {
    const { image, world } = person(3, 0.4);
    const joints = mapLandmarks(image, world, CAMERA, 3000, new VisibilityHysteresis());
    const at = (name: keyof typeof SENSOR_INDEX) => joints[SENSOR_INDEX[name]]!;
    expect(at('neck')[2]).toBeCloseTo(3000, 6);
    // 0.4 m to the image's right: sensor x +400 mm; the neck 0.48 − 0.13 m above the camera's axis.
    expect(at('neck')[0]).toBeCloseTo(400, 1);
    expect(at('neck')[1]).toBeCloseTo(610, 1);
    expect(at('head')[1]).toBeGreaterThan(at('neck')[1]);
    expect(at('head')[1] - at('neck')[1]).toBeCloseTo(120, 1);
    expect(at('leftShoulder')[0] - at('rightShoulder')[0]).toBeCloseTo(380, 1);
    expect(at('leftHand')[0]).toBeCloseTo(400 + 260, 1);
    // Nearer the camera (MediaPipe z negative) is a smaller sensor z.
    expect(at('leftHand')[2]).toBeCloseTo(3000 - 50, 1);
    // Torso halfway between mid-shoulders and mid-hips.
    expect(at('torso')[1]).toBeCloseTo((at('neck')[1] + (at('leftHip')[1] + at('rightHip')[1]) / 2) / 2, 1);
    expect(at('leftFoot')[1]).toBeLessThan(at('leftKnee')[1]);
    for (const joint of joints) {
      expect(joint![3]).toBe(1);
      expect(joint!.slice(4)).toEqual([0, 0, 0, 1, 0]); // no orientation
    }
  });

  it('must call joints outside the image unseen, whatever visibility the estimator gives them', () => {
    const { image, world } = person(0.6, 0, 0.99, -0.5);
    // At 0.6 m a desk framing aimed at the face cuts the body at the chest: hips, knees and ankles lie below the image.
    expect(image[LANDMARK.leftHip].y).toBeGreaterThan(1);
    const joints = mapLandmarks(image, world, CAMERA, 600, new VisibilityHysteresis());
    for (const name of ['leftHip', 'rightHip', 'leftKnee', 'rightKnee', 'leftFoot', 'rightFoot', 'torso'] as const) expect(joints[SENSOR_INDEX[name]]![3], name).toBe(0);
    for (const name of ['head', 'neck', 'leftShoulder', 'rightShoulder'] as const) expect(joints[SENSOR_INDEX[name]]![3], name).toBe(1);
  });

  it('must turn visibility into 1, 0.5 or 0 with hysteresis', () => {
    const hysteresis = new VisibilityHysteresis();
    const seq = [0.9, 0.45, 0.39, 0.25, 0.15, 0.25, 0.35, 0.55, 0.45].map((v) => hysteresis.update(0, v));
    expect(seq).toEqual([1, 1, 0.5, 0.5, 0, 0, 0.5, 1, 1]);
  });

  it('must smooth the distance, start at the default and give null without landmarks', () => {
    const mapper = new LandmarkMapper(CAMERA);
    expect(mapper.map(undefined, undefined, 0)).toBeNull();
    expect(Number.isNaN(mapper.distanceMm)).toBe(true);
    const near = person(1);
    mapper.map(near.image, near.world, 0);
    expect(mapper.distanceMm).toBeCloseTo(1000, -1);
    const far = person(2);
    mapper.map(far.image, far.world, 100);
    expect(mapper.distanceMm).toBeGreaterThan(1000);
    expect(mapper.distanceMm).toBeLessThan(1500);
    const hidden = person(2, 0, 0.1);
    const fresh = new LandmarkMapper(CAMERA);
    expect(fresh.map(hidden.image, hidden.world, 0)!.joints[SENSOR_INDEX.neck]![2]).toBe(DEFAULT_DISTANCE_MM);
  });
});

/** Landmarks the page's estimator found in the shared clips (npm run record:landmarks). */
interface RecordedLandmarks {
  width: number;
  height: number;
  frames: { t: number; image: number[][] | null; world: number[][] | null }[];
}
const fixture = (name: string): RecordedLandmarks => JSON.parse(readFileSync(fileURLToPath(new URL(`../fixtures/camera/${name}.landmarks.json`, import.meta.url)), 'utf8'));
const asLandmarks = (list: number[][] | null) => list?.map(([x, y, z, visibility]) => ({ x, y, z, visibility }));
const database = readSegmentDatabase(new Uint8Array(readFileSync(fileURLToPath(new URL('../../public/segments.bin', import.meta.url)))));

/** Runs recorded landmarks through the mapping and a pipeline at their own times; per frame the user and the reliable joints. */
function runClip(name: string) {
  const clip = fixture(name);
  const mapper = new LandmarkMapper({ horizontalFovDegrees: 65, aspect: clip.width / clip.height });
  const pipeline = new SynthesisPipeline(database);
  const frame = createSensorFrame();
  return clip.frames.map((f) => {
    const user = mapper.map(asLandmarks(f.image), asLandmarks(f.world), f.t);
    sensorFrameFromUser(user, frame);
    const output = pipeline.processFrame(frame, f.t);
    return { t: f.t, user, reliable: Array.from(output.jointReliable), predicted: Float32Array.from(output.predictedPositions), distance: mapper.distanceMm };
  });
}

describe('landmark mapping on the shared clips', () => {
  it('must map a full-body take to 15 seen joints, the pipeline taking almost all of them', () => {
    const frames = runClip('squats-full-body');
    expect(frames.length).toBeGreaterThan(40);
    const found = frames.filter((f) => f.user !== null);
    expect(found.length / frames.length).toBeGreaterThan(0.9);
    let seen = 0;
    let reliable = 0;
    for (const f of found) {
      seen += f.user!.joints.filter((j) => j![3] === 1).length;
      reliable += f.reliable.reduce((s, r) => s + r, 0);
    }
    expect(seen / (found.length * 15)).toBeGreaterThan(0.95);
    expect(reliable / (found.length * 15)).toBeGreaterThan(0.85);
    // A person standing in a room: 0.7–4 m from the camera, head above the feet by about a body height.
    const last = found[found.length - 1];
    expect(last.distance).toBeGreaterThan(700);
    expect(last.distance).toBeLessThan(4000);
  });

  it('must see no legs in a desk framing, and the raised hand above the head where the estimator sees it', () => {
    const frames = runClip('thumbs-up-upper-body');
    for (const f of frames) {
      if (f.user === null) continue;
      for (const name of ['leftHip', 'rightHip', 'leftKnee', 'rightKnee', 'leftFoot', 'rightFoot'] as const) expect(f.user.joints[SENSOR_INDEX[name]]![3]).toBe(0);
      expect(f.user.joints[SENSOR_INDEX.head]![3]).toBe(1);
    }
    // About 2 s in the thumb is raised: the right hand is seen, taken from the sensor, and above the head.
    const raised = frames.filter((f) => f.t > 1500 && f.t < 3000 && f.user !== null && f.reliable[SENSOR_INDEX.rightHand] === 1 && f.user.joints[SENSOR_INDEX.rightHand]![1] > f.user.joints[SENSOR_INDEX.head]![1]);
    expect(raised.length).toBeGreaterThan(0);
    for (const f of raised) expect(f.predicted[SENSOR_INDEX.rightHand * 3 + 1]).toBeGreaterThan(f.predicted[SENSOR_INDEX.neck * 3 + 1]);
  });
});
