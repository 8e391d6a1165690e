/**
 * Expected position noise of a depth-sensor skeleton joint at a given distance.
 *
 * Structured-light depth error grows with the square of the distance (Khoshelham & Elberink,
 * "Accuracy and resolution of Kinect depth data", 2012: σ_z ≈ 1.4 mm · z² with z in metres, for
 * the raw depth of a point). Skeleton joints are fitted to many points but wander more than one
 * point (NiTE's joints jitter by about a centimetre at 2–3 m), so the model is
 * σ(z) = JOINT_NOISE_BASE + JOINT_NOISE_QUADRATIC · z², metres, for the noisiest axis (depth).
 * The coefficients are those of the simulator's noise model for the depth axis of a hand, the
 * noisiest joint (docs/reliability.md); the cues use σ(z) only as a unit for their tolerances.
 */
export const JOINT_NOISE_BASE = 0.0007;
export const JOINT_NOISE_QUADRATIC = 0.0027;

/** σ of a joint's position noise at `depthMetres` from the sensor, metres. */
export function jointNoiseSigma(depthMetres: number): number {
  const z = depthMetres > 0 ? depthMetres : 0;
  return JOINT_NOISE_BASE + JOINT_NOISE_QUADRATIC * z * z;
}
