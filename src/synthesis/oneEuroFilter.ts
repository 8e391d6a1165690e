/**
 * One Euro filter (Casiez, Roussel, Vogel 2012) for joint positions: a first-order low-pass
 * whose cutoff rises with speed, so a still joint loses its jitter and a fast one keeps up.
 * One filter per 3-D point; the cutoff follows the point's speed (norm of its filtered
 * velocity), so it does not depend on the axes. Units: positions in metres, cutoffs in Hz,
 * beta in Hz per (m/s). State is preallocated; filter() allocates nothing.
 */
export interface OneEuroSettings {
  /** Cutoff of a still point, Hz. */
  minCutoff: number;
  /** Cutoff increase per m/s of speed, Hz·s/m. */
  beta: number;
  /** Cutoff of the velocity estimate, Hz. */
  derivativeCutoff: number;
}

function smoothingFactor(cutoff: number, dt: number): number {
  const tau = 1 / (2 * Math.PI * cutoff);
  return 1 / (1 + tau / dt);
}

export class OneEuroFilter {
  private readonly points: number;
  private readonly value: Float64Array;
  private readonly velocity: Float64Array;
  private readonly primed: Uint8Array;
  settings: OneEuroSettings;

  constructor(points: number, settings: OneEuroSettings) {
    this.points = points;
    this.value = new Float64Array(points * 3);
    this.velocity = new Float64Array(points * 3);
    this.primed = new Uint8Array(points);
    this.settings = settings;
  }

  /** Forgets point `index` (or every point): its next sample passes through unfiltered. */
  reset(index = -1): void {
    if (index < 0) this.primed.fill(0);
    else this.primed[index] = 0;
  }

  /**
   * Filters point `index` of `input` (flat [n×3]) in place of `output` (may be the same array)
   * after dt seconds.
   */
  filter(index: number, input: ArrayLike<number>, output: Float32Array | Float64Array, dt: number): void {
    const o = index * 3;
    if (!this.primed[index] || !(dt > 0)) {
      for (let c = 0; c < 3; c++) {
        this.value[o + c] = input[o + c];
        this.velocity[o + c] = 0;
        output[o + c] = input[o + c];
      }
      this.primed[index] = 1;
      return;
    }
    const { minCutoff, beta, derivativeCutoff } = this.settings;
    const derivativeAlpha = smoothingFactor(derivativeCutoff, dt);
    let speedSquared = 0;
    for (let c = 0; c < 3; c++) {
      const raw = (input[o + c] - this.value[o + c]) / dt;
      const v = this.velocity[o + c] + derivativeAlpha * (raw - this.velocity[o + c]);
      this.velocity[o + c] = v;
      speedSquared += v * v;
    }
    const alpha = smoothingFactor(minCutoff + beta * Math.sqrt(speedSquared), dt);
    for (let c = 0; c < 3; c++) {
      const filtered = this.value[o + c] + alpha * (input[o + c] - this.value[o + c]);
      this.value[o + c] = filtered;
      output[o + c] = filtered;
    }
  }

  get size(): number {
    return this.points;
  }
}
