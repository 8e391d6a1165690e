import { BONE_COUNT } from '../../skeleton/canonicalSkeleton';

/**
 * Cue (b), continuity of the pose transition (method.md §2.2): a bone may not turn faster, or
 * change its angular velocity faster, than the stored motion ever does.
 *
 * The motion measured is the swing of each bone: the turn of its direction in its parent's
 * frame (the direction the local rotation gives the bone, boneDirections.ts) from one frame to
 * the next. The twist about the bone is left out on purpose: the sensor gives no twist for most
 * bones, and the twist toCanonical derives from a limb's bend plane jumps when the limb passes
 * through straight, which would read as impossible speeds on a perfectly tracked arm. The swing
 * is never faster than the whole local rotation, so the database's limits of the local rotation
 * (`limits` [B×4]: p99.9 speed rad/s, p99.9 acceleration rad/s²) stay upper bounds.
 *
 * Angular velocity: axis (d₀ × d₁)/|d₀ × d₁| times the angle between d₀ and d₁, divided by dt;
 * acceleration: the change of that vector divided by dt. Ratios: value / max(floor, margin ×
 * limit), the floor absorbing the sensor noise of the bone's end joints (computed by the caller).
 *
 * State in/out, typed arrays owned by the caller; nothing is allocated:
 *   previousDirection [B×3], previousValid [B]      last frame's trusted bone directions
 *   omega [B×3], omegaValid [B]                     angular velocities, read then overwritten
 * Writes outSpeedRatio [B] and outAccelerationRatio [B] (0 where not measurable).
 */
export interface ContinuityLimits {
  readonly limits: Float32Array;
  readonly speedMargin: number;
  readonly accelerationMargin: number;
  /** [B] speed below which a bone never fails, rad/s (the sensor noise of its end joints). */
  readonly speedFloor: Float32Array;
  /** [B] acceleration below which a bone never fails, rad/s². */
  readonly accelerationFloor: Float32Array;
  /**
   * [B] factor on the database's limits, ≥ 1: a bone whose joints this tracker puts closer
   * together than the database's (Azure Kinect's neck halfway up the neck) turns faster for the
   * same motion of its end, by the ratio of the lengths.
   */
  readonly limitScale: Float32Array;
}

export function continuityCue(
  direction: Float32Array,
  valid: Uint8Array,
  previousDirection: Float32Array,
  previousValid: Uint8Array,
  omega: Float32Array,
  omegaValid: Uint8Array,
  dt: number,
  settings: ContinuityLimits,
  outSpeedRatio: Float32Array,
  outAccelerationRatio: Float32Array,
): void {
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    outSpeedRatio[bone] = 0;
    outAccelerationRatio[bone] = 0;
    if (valid[bone] !== 1 || previousValid[bone] !== 1 || !(dt > 0)) {
      omegaValid[bone] = 0;
      continue;
    }
    const d = bone * 3;
    const ax = previousDirection[d], ay = previousDirection[d + 1], az = previousDirection[d + 2];
    const bx = direction[d], by = direction[d + 1], bz = direction[d + 2];
    const cx = ay * bz - az * by;
    const cy = az * bx - ax * bz;
    const cz = ax * by - ay * bx;
    const sine = Math.hypot(cx, cy, cz);
    const angle = Math.atan2(sine, ax * bx + ay * by + az * bz);
    const scale = sine > 1e-9 ? angle / sine / dt : 0;
    const wx = cx * scale;
    const wy = cy * scale;
    const wz = cz * scale;
    outSpeedRatio[bone] = angle / dt / Math.max(settings.speedFloor[bone], settings.speedMargin * settings.limits[bone * 4] * settings.limitScale[bone]);
    if (omegaValid[bone] === 1) {
      const acceleration = Math.hypot(wx - omega[d], wy - omega[d + 1], wz - omega[d + 2]) / dt;
      outAccelerationRatio[bone] = acceleration / Math.max(settings.accelerationFloor[bone], settings.accelerationMargin * settings.limits[bone * 4 + 1] * settings.limitScale[bone]);
    }
    omega[d] = wx;
    omega[d + 1] = wy;
    omega[d + 2] = wz;
    omegaValid[bone] = 1;
  }
}
