import { Matrix4, Vector3, type Quaternion } from 'three';

const basis = new Matrix4();
const xAxis = new Vector3();
const yAxis = new Vector3();
const zAxis = new Vector3();
const leftAxis = new Vector3();

/**
 * Orthonormal frame with y along `up` and x as close to `x` as possible → rotation in `target`.
 * Returns false (and leaves `target` alone) when either axis is degenerate. The up axis comes
 * from the long trunk baselines (hips → torso → neck, 25–30 cm) and is kept exactly, so forward
 * kinematics puts the torso and neck where they were sensed; the side axis comes from the short
 * hip and shoulder lines (18–36 cm) and only sets the twist, so their noise does not tilt the trunk.
 */
export function trunkFrameRotation(x: Vector3, up: Vector3, target: Quaternion): boolean {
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

/** Heading (radians) of a body turned by `rotation`: its left axis x maps to forward = (−x.z, x.x) on the floor. */
export function headingOf(rotation: Quaternion): number {
  leftAxis.set(1, 0, 0).applyQuaternion(rotation);
  return Math.atan2(-leftAxis.z, leftAxis.x);
}
