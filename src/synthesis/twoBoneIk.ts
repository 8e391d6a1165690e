import { Quaternion, Vector3 } from 'three';

const upper = new Vector3();
const lower = new Vector3();
const direction = new Vector3();
const pole = new Vector3();
const reachEnd = new Vector3();
const knee = new Vector3();
const swung = new Vector3();
const wanted = new Vector3();
const lowerSwing = new Quaternion();

/**
 * Two-bone IK (hip–knee–ankle). Finds world-space corrections so that the chain
 * root → middle → end reaches `target` (or as near as the bone lengths allow) with the middle
 * joint staying on the side it bends to now: the new upper bone's world rotation is
 * upperCorrection · (its world rotation), the new lower bone's is lowerCorrection · (its world
 * rotation). Positions in metres; no allocation.
 */
export function solveTwoBoneIk(root: Vector3, middle: Vector3, end: Vector3, target: Vector3, upperCorrection: Quaternion, lowerCorrection: Quaternion): void {
  upperCorrection.identity();
  lowerCorrection.identity();
  upper.subVectors(middle, root);
  lower.subVectors(end, middle);
  const a = upper.length();
  const b = lower.length();
  direction.subVectors(target, root);
  const distance = direction.length();
  if (a < 1e-6 || b < 1e-6 || distance < 1e-6) return;
  direction.divideScalar(distance);
  const reach = Math.min(Math.max(distance, Math.abs(a - b) + 1e-4), a + b - 1e-4);
  // The side the middle joint bends to: its offset from the line root → end, kept in the new plane.
  pole.subVectors(end, root).normalize();
  pole.multiplyScalar(-upper.dot(pole)).add(upper);
  pole.addScaledVector(direction, -pole.dot(direction));
  if (pole.lengthSq() < 1e-10) {
    pole.set(0, 0, 1).addScaledVector(direction, -direction.z);
    if (pole.lengthSq() < 1e-10) pole.set(1, 0, 0).addScaledVector(direction, -direction.x);
  }
  pole.normalize();
  // Angle at the root between the chain's end direction and the upper bone (law of cosines).
  const cosine = Math.min(1, Math.max(-1, (a * a + reach * reach - b * b) / (2 * a * reach)));
  const sine = Math.sqrt(1 - cosine * cosine);
  knee.copy(root).addScaledVector(direction, a * cosine).addScaledVector(pole, a * sine);
  upperCorrection.setFromUnitVectors(upper.divideScalar(a), wanted.subVectors(knee, root).normalize());
  reachEnd.copy(root).addScaledVector(direction, reach);
  swung.copy(lower).divideScalar(b).applyQuaternion(upperCorrection);
  lowerSwing.setFromUnitVectors(swung, wanted.subVectors(reachEnd, knee).normalize());
  lowerCorrection.multiplyQuaternions(lowerSwing, upperCorrection);
}
