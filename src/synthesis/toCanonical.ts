import { Matrix4, Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, REST_END_SITES, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { sensorToCanonicalPosition, mirrorQuaternionZ } from '../skeleton/sensorSpace';
import type { SensorFrame } from './sensorFrame';

/**
 * From one sensor frame to canonical bone rotations (pure, no allocation per frame).
 *
 * Output (canonical world space: metres, y up, the body faces +z at heading 0):
 *   jointPositions [15×3]  the sensor joints converted from sensor space
 *   worldRotations [B×4]   world rotations of the bones the used joints determine
 *   boneSensed     [B]     1 where worldRotations holds a sensed value
 *   rootPosition   [3]     the hips joint, when rootSensed
 *   heading                body heading (radians), from the hips or else the shoulders, when headingSensed
 *
 * Swing comes from bone directions. Twist: hips and upper body from their joint triangles;
 * upper arms from the elbow's bend plane (CMU's elbow hinge bends the forearm forward and 30°
 * up in the upper arm's frame, measured on the shipped database); thighs from the knee's bend
 * plane only when it bends the anatomical way (a knee bent backwards stays visible to the
 * pose-constraint cue); the head from the sensor's head orientation when its confidence ≥ 0.5.
 * The spine's bend is spread evenly over spine, chest and upperChest.
 */
export interface CanonicalObservation {
  jointPositions: Float32Array;
  worldRotations: Float32Array;
  boneSensed: Uint8Array;
  /**
   * 1 where a sensed bone's direction is measured but not its twist about itself: an upper arm
   * or thigh whose hand or foot is not used (the end joint's bend plane sets that twist). The
   * synthesis takes such a bone's twist from the segment.
   */
  boneDirectionOnly: Uint8Array;
  rootPosition: Float32Array;
  rootSensed: boolean;
  heading: number;
  headingSensed: boolean;
}

export function createCanonicalObservation(): CanonicalObservation {
  return {
    jointPositions: new Float32Array(SENSOR_JOINT_COUNT * 3),
    worldRotations: new Float32Array(BONE_COUNT * 4),
    boneSensed: new Uint8Array(BONE_COUNT),
    boneDirectionOnly: new Uint8Array(BONE_COUNT),
    rootPosition: new Float32Array(3),
    rootSensed: false,
    heading: 0,
    headingSensed: false,
  };
}

/** Direction of the elbow bend in the upper arm's frame, as the angle from +z toward +y (radians). */
export const ELBOW_BEND_ANGLE = Math.atan2(0.404, 0.7);
/** Bend (sine of the angle between the bones) under which a limb counts as straight: no twist from its plane. */
const STRAIGHT_LIMB = 0.17;
const BENT_LIMB = 0.42;
/** Height of the hips joint above the hip joints in the rest pose, metres. */
const HIP_JOINT_DROP = 0.08;

const J = SENSOR_INDEX;
const B = BONE_INDEX;
const basis = new Matrix4();
const xAxis = new Vector3();
const yAxis = new Vector3();
const zAxis = new Vector3();
const a = new Vector3();
const b = new Vector3();
const c = new Vector3();
const restDirection = new Vector3();
const hipsRotation = new Quaternion();
const upperRotation = new Quaternion();
const relative = new Quaternion();
const step = new Quaternion();
const swing = new Quaternion();
const twist = new Quaternion();
const inverse = new Quaternion();
const identity = new Quaternion();
const headRotation = new Quaternion();

const leftClavicle = new Quaternion();
const rightClavicle = new Quaternion();

/** The sensed clavicle's world rotation, or the upper body's when the clavicle is not sensed. */
function parentOf(out: CanonicalObservation, bone: number, target: Quaternion): Quaternion {
  return out.boneSensed[bone] ? target.fromArray(out.worldRotations as unknown as number[], bone * 4) : target.copy(upperRotation);
}

/** A joint the caller lets us use and that the sensor tracks (module-level: no closure per frame). */
function usable(frame: SensorFrame, use: Uint8Array, index: number): boolean {
  return use[index] === 1 && frame.confidences[index] > 0;
}

function smoothstep(edge0: number, edge1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
  return t * t * (3 - 2 * t);
}

function joint(out: CanonicalObservation, index: number, target: Vector3): Vector3 {
  return target.fromArray(out.jointPositions as unknown as number[], index * 3);
}

/**
 * Orthonormal frame with y along `up` and x as close to `x` as possible → rotation. The up axis
 * comes from the long trunk baselines (hips → torso → neck, 25–30 cm) and is kept exactly, so
 * forward kinematics puts the torso and neck where they were sensed; the side axis comes from
 * the short hip and shoulder lines (18–36 cm) and only sets the twist, so their noise does not
 * tilt the trunk.
 */
function frameRotation(x: Vector3, up: Vector3, target: Quaternion): boolean {
  yAxis.copy(up);
  if (yAxis.lengthSq() < 1e-8) return false;
  yAxis.normalize();
  xAxis.copy(x).addScaledVector(yAxis, -x.dot(yAxis));
  if (xAxis.lengthSq() < 1e-8) return false;
  xAxis.normalize();
  zAxis.crossVectors(xAxis, yAxis);
  target.setFromRotationMatrix(basis.makeBasis(xAxis, yAxis, zAxis));
  return true;
}

function store(out: CanonicalObservation, bone: number, q: Quaternion): void {
  q.toArray(out.worldRotations as unknown as number[], bone * 4);
  out.boneSensed[bone] = 1;
}

/**
 * World rotation of a limb bone from its direction: swing from the parent's rest direction,
 * then twist about the bone so the child bone bends in the expected plane. Writes to `target`.
 */
function limbRotation(parent: Quaternion, bone: number, direction: Vector3, child: Vector3 | null, axis: 'arm' | 'leg', target: Quaternion): void {
  restDirection.fromArray(REST_END_SITES as unknown as number[], bone * 3).normalize().applyQuaternion(parent);
  swing.setFromUnitVectors(restDirection, direction);
  target.multiplyQuaternions(swing, parent);
  if (!child) return;
  // The child's direction in this bone's frame decides the twist.
  c.copy(child).applyQuaternion(inverse.copy(target).invert());
  if (axis === 'arm') {
    const bend = Math.sqrt(c.y * c.y + c.z * c.z);
    const weight = smoothstep(STRAIGHT_LIMB, BENT_LIMB, bend);
    if (weight === 0) return;
    const angle = (ELBOW_BEND_ANGLE - Math.atan2(c.y, c.z)) * weight;
    twist.setFromAxisAngle(a.set(1, 0, 0), wrapAngle(angle));
  } else {
    const bend = Math.sqrt(c.x * c.x + c.z * c.z);
    // Only a knee that bends backwards (child toward −z) defines the thigh's twist.
    const chi = Math.atan2(c.x, -c.z);
    if (Math.abs(chi) > Math.PI / 2) return;
    const weight = smoothstep(STRAIGHT_LIMB, BENT_LIMB, bend);
    if (weight === 0) return;
    twist.setFromAxisAngle(a.set(0, 1, 0), -chi * weight);
  }
  target.multiply(twist);
}

function wrapAngle(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}

/**
 * Computes the canonical observation of a sensor frame from the joints with use[j] = 1
 * (callers pass "present with pc > 0" for the reliability cues, and the reliable joints for
 * synthesis). Writes into `out`; allocates nothing.
 */
export function toCanonical(frame: SensorFrame, use: Uint8Array, out: CanonicalObservation): void {
  out.boneSensed.fill(0);
  out.boneDirectionOnly.fill(0);
  out.rootSensed = false;
  out.headingSensed = false;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) sensorToCanonicalPosition(frame.positions, j * 3, out.jointPositions, j * 3);
  // Hips: the hip line gives x; torso (or neck) above the hips' midpoint gives up.
  let hipsKnown = false;
  if (usable(frame, use, J.leftHip) && usable(frame, use, J.rightHip) && (usable(frame, use, J.torso) || usable(frame, use, J.neck))) {
    joint(out, J.leftHip, a).sub(joint(out, J.rightHip, b));
    const midHip = joint(out, J.leftHip, c).add(joint(out, J.rightHip, b)).multiplyScalar(0.5);
    const top = joint(out, usable(frame, use, J.torso) ? J.torso : J.neck, b).sub(midHip);
    if (frameRotation(a, top, hipsRotation)) {
      hipsKnown = true;
      store(out, B.hips, hipsRotation);
      joint(out, J.leftHip, a).add(joint(out, J.rightHip, b)).multiplyScalar(0.5);
      b.set(0, HIP_JOINT_DROP, 0).applyQuaternion(hipsRotation);
      a.add(b).toArray(out.rootPosition as unknown as number[]);
      out.rootSensed = true;
      out.heading = headingFromX(a.set(1, 0, 0).applyQuaternion(hipsRotation));
      out.headingSensed = true;
    }
  }

  // Upper body: the shoulder line gives x; neck above the torso (or the hips) gives up.
  let upperKnown = false;
  if (usable(frame, use, J.leftShoulder) && usable(frame, use, J.rightShoulder)) {
    joint(out, J.leftShoulder, a).sub(joint(out, J.rightShoulder, b));
    let upKnown = false;
    if (usable(frame, use, J.neck) && usable(frame, use, J.torso)) {
      joint(out, J.neck, b).sub(joint(out, J.torso, c));
      upKnown = true;
    } else if (usable(frame, use, J.neck) && hipsKnown) {
      b.copy(joint(out, J.neck, b)).sub(c.fromArray(out.rootPosition as unknown as number[]));
      upKnown = true;
    } else {
      b.set(0, 1, 0);
    }
    if (frameRotation(a, b, upperRotation)) {
      if (!out.headingSensed) {
        out.heading = headingFromX(c.set(1, 0, 0).applyQuaternion(upperRotation));
        out.headingSensed = true;
      }
      if (upKnown && hipsKnown) {
        // hips⁻¹ · upper spread evenly over the three spine bones. The torso only tilts the upper
        // body (neck − torso): trackers put it anywhere from the chest (NiTE2) to the bottom of
        // the spine (Kinect v1's Spine, 10 cm above the hips joint), and splitting the chain at
        // it bent the spine by the convention and made Kinect v1's neck and head jitter
        // (docs/evaluation.md, "Sensor sites").
        relative.copy(hipsRotation).invert().multiply(upperRotation);
        step.copy(identity).slerp(relative, 1 / 3);
        swing.copy(hipsRotation).multiply(step);
        store(out, B.spine, swing);
        swing.multiply(step);
        store(out, B.chest, swing);
        store(out, B.upperChest, upperRotation);
      }
      upperKnown = true;
    }
  }

  // Neck and head: the head turns with its own orientation when the sensor gives one; the neck
  // points at the sensed head centre. (Pointing it at the head bone's joint, the head site below the
  // centre, measured it over 6 cm where a tracker puts its neck halfway up the neck (Azure), and
  // the continuity cue took that noise for a head turning too fast: docs/reliability.md. The
  // synthesis aims the output's neck at the head site itself.)
  if (upperKnown && usable(frame, use, J.neck) && usable(frame, use, J.head)) {
    const headOriented = frame.orientationConfidences[J.head] >= 0.5;
    joint(out, J.head, a);
    if (headOriented) {
      mirrorQuaternionZ(frame.orientations, J.head * 4, out.worldRotations, B.head * 4);
      headRotation.fromArray(out.worldRotations as unknown as number[], B.head * 4).normalize();
    }
    a.sub(joint(out, J.neck, b));
    if (a.lengthSq() > 1e-8) {
      limbRotation(upperRotation, B.neck, a.normalize(), null, 'arm', swing);
      store(out, B.neck, swing);
      if (headOriented) store(out, B.head, headRotation);
      else store(out, B.head, swing);
    }
  }

  if (upperKnown && usable(frame, use, J.neck)) {
    clavicle(out, B.leftShoulder, J.leftShoulder, usable(frame, use, J.leftShoulder));
    clavicle(out, B.rightShoulder, J.rightShoulder, usable(frame, use, J.rightShoulder));
  }
  if (upperKnown) {
    limb(frame, use, out, parentOf(out, B.leftShoulder, leftClavicle), B.leftUpperArm, B.leftLowerArm, J.leftShoulder, J.leftElbow, J.leftHand, 'arm');
    limb(frame, use, out, parentOf(out, B.rightShoulder, rightClavicle), B.rightUpperArm, B.rightLowerArm, J.rightShoulder, J.rightElbow, J.rightHand, 'arm');
  }
  if (hipsKnown) {
    limb(frame, use, out, hipsRotation, B.leftUpperLeg, B.leftLowerLeg, J.leftHip, J.leftKnee, J.leftFoot, 'leg');
    limb(frame, use, out, hipsRotation, B.rightUpperLeg, B.rightLowerLeg, J.rightHip, J.rightKnee, J.rightFoot, 'leg');
  }
}

const clavicleOrigin = new Vector3();
const clavicleRotation = new Quaternion();

/**
 * A clavicle points from its root beside the base of the neck to the sensed shoulder: its root
 * is the neck joint plus the rest offset (upperChest → shoulder root) − (upperChest → neck),
 * turned with the upper body. Shrugs and forward rolls of the shoulders come out of this.
 */
function clavicle(out: CanonicalObservation, bone: number, shoulder: number, known: boolean): void {
  if (!known) return;
  const neck = B.neck;
  clavicleOrigin
    .set(REST_OFFSETS[bone * 3] - REST_OFFSETS[neck * 3], REST_OFFSETS[bone * 3 + 1] - REST_OFFSETS[neck * 3 + 1], REST_OFFSETS[bone * 3 + 2] - REST_OFFSETS[neck * 3 + 2])
    .applyQuaternion(upperRotation)
    .add(joint(out, J.neck, b));
  joint(out, shoulder, a).sub(clavicleOrigin);
  if (a.lengthSq() < 1e-8) return;
  limbRotation(upperRotation, bone, a.normalize(), null, 'arm', clavicleRotation);
  store(out, bone, clavicleRotation);
}

const upperDirection = new Vector3();
const lowerDirection = new Vector3();
const upperWorld = new Quaternion();
const lowerWorld = new Quaternion();

function limb(
  frame: SensorFrame,
  use: Uint8Array,
  out: CanonicalObservation,
  parent: Quaternion,
  upperBone: number,
  lowerBone: number,
  root: number,
  middle: number,
  end: number,
  axis: 'arm' | 'leg',
): void {
  if (!usable(frame, use, root) || !usable(frame, use, middle)) return;
  joint(out, middle, upperDirection).sub(joint(out, root, a));
  if (upperDirection.lengthSq() < 1e-8) return;
  upperDirection.normalize();
  const endKnown = usable(frame, use, end);
  if (endKnown) {
    joint(out, end, lowerDirection).sub(joint(out, middle, a));
    if (lowerDirection.lengthSq() < 1e-8) return;
    lowerDirection.normalize();
  }
  limbRotation(parent, upperBone, upperDirection, endKnown ? lowerDirection : null, axis, upperWorld);
  store(out, upperBone, upperWorld);
  if (!endKnown) out.boneDirectionOnly[upperBone] = 1;
  if (endKnown) {
    limbRotation(upperWorld, lowerBone, lowerDirection, null, axis, lowerWorld);
    store(out, lowerBone, lowerWorld);
    // The wrist is not measured (NiTE2's hand joint is a point): the hand continues the forearm,
    // so the sensed hand point stays on the forearm's line.
    if (axis === 'arm') store(out, lowerBone + 1, lowerWorld);
  }
}

/** Heading of a body whose left axis is `x` (forward = (−x.z, x.x) on the floor). */
function headingFromX(x: Vector3): number {
  return Math.atan2(-x.z, x.x);
}
