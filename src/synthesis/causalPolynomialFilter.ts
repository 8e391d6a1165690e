/**
 * Causal local polynomial smoothing of 3-D points (a Savitzky–Golay filter evaluated at the
 * newest sample, with the real sample times): each output is the value at "now" of the
 * least-squares polynomial of degree `degree` through the point's last `window` samples.
 * Motion that is a polynomial of that degree over the window passes with no lag at all (a
 * constant-velocity or constant-acceleration gesture is not delayed, unlike a low-pass), while
 * the noise of the samples is averaged. It leaves high-frequency residue that a light low-pass
 * after it removes; together they delay real motion by about one frame where a low-pass of the
 * same smoothness delays it by two (docs/evaluation.md, "Smoothing").
 *
 * Layout: per point a ring of `window` samples [window×3] and their times (seconds); a point
 * with fewer than degree + 1 samples since its reset passes through unchanged. Sample times
 * may be uneven (a camera source). Preallocated; filter() allocates nothing.
 */
export interface CausalPolynomialSettings {
  /** Samples in the fit (the window), ≥ degree + 1. */
  readonly window: number;
  /** Degree of the polynomial, 1 (line) or 2 (parabola). */
  readonly degree: 1 | 2;
}

/** Times are scaled to this unit in the fit so the normal equations stay well conditioned, s. */
const TIME_UNIT = 1 / 30;

export class CausalPolynomialFilter {
  readonly settings: CausalPolynomialSettings;
  private readonly values: Float64Array;
  private readonly times: Float64Array;
  private readonly counts: Uint16Array;
  private readonly heads: Uint16Array;
  /** Normal equations (at most 3×3) and the right-hand sides of the three axes. */
  private readonly normal = new Float64Array(9);
  private readonly rhs = new Float64Array(9);

  constructor(points: number, settings: CausalPolynomialSettings) {
    if (!(Number.isInteger(settings.window) && settings.window >= settings.degree + 1 && settings.window <= 256)) {
      throw new RangeError(`window must be a whole number from ${settings.degree + 1} to 256 (got ${settings.window})`);
    }
    this.settings = settings;
    this.values = new Float64Array(points * settings.window * 3);
    this.times = new Float64Array(points * settings.window);
    this.counts = new Uint16Array(points);
    this.heads = new Uint16Array(points);
  }

  /** Forgets point `index` (or every point): its fit starts again from the next sample. */
  reset(index = -1): void {
    if (index < 0) this.counts.fill(0);
    else this.counts[index] = 0;
  }

  /**
   * Adds point `index` of `input` (flat [n×3]) sampled at time `t` (seconds, increasing) and
   * writes the fitted value at `t` to the same point of `output` (may be the same array).
   */
  filter(index: number, input: ArrayLike<number>, output: Float32Array | Float64Array, t: number): void {
    const { window, degree } = this.settings;
    const o = index * 3;
    const slot = this.heads[index];
    const base = index * window;
    this.times[base + slot] = t;
    for (let c = 0; c < 3; c++) this.values[(base + slot) * 3 + c] = input[o + c];
    this.heads[index] = (slot + 1) % window;
    const count = Math.min(window, this.counts[index] + 1);
    this.counts[index] = count;
    // Too few samples, or times that do not increase, for the fit: the sample passes.
    if (count < degree + 2) {
      for (let c = 0; c < 3; c++) output[o + c] = input[o + c];
      return;
    }
    const size = degree + 1;
    const normal = this.normal;
    const rhs = this.rhs;
    normal.fill(0);
    rhs.fill(0);
    for (let i = 0; i < count; i++) {
      const s = (slot - i + window) % window;
      const tau = (this.times[base + s] - t) / TIME_UNIT;
      const p1 = tau;
      const p2 = tau * tau;
      // Rows of the design matrix are [1, τ, τ²]; accumulate AᵀA and Aᵀy.
      normal[0] += 1;
      normal[1] += p1;
      normal[4] += p2;
      if (degree === 2) {
        normal[2] += p2;
        normal[5] += p2 * p1;
        normal[8] += p2 * p2;
      }
      for (let c = 0; c < 3; c++) {
        const y = this.values[(base + s) * 3 + c];
        rhs[c * 3] += y;
        rhs[c * 3 + 1] += p1 * y;
        if (degree === 2) rhs[c * 3 + 2] += p2 * y;
      }
    }
    normal[3] = normal[1];
    normal[6] = normal[2];
    normal[7] = normal[5];
    const determinant = size === 2 ? normal[0] * normal[4] - normal[1] * normal[3] : determinant3(normal);
    if (!(Math.abs(determinant) > 1e-9)) {
      for (let c = 0; c < 3; c++) output[o + c] = input[o + c];
      return;
    }
    for (let c = 0; c < 3; c++) output[o + c] = size === 2 ? (rhs[c * 3] * normal[4] - normal[1] * rhs[c * 3 + 1]) / determinant : interceptOf3(normal, rhs, c * 3, determinant);
  }
}

function determinant3(m: Float64Array): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/** First unknown of the 3×3 system m·x = rhs[k..k+2] by Cramer's rule. */
function interceptOf3(m: Float64Array, rhs: Float64Array, k: number, determinant: number): number {
  const b0 = rhs[k];
  const b1 = rhs[k + 1];
  const b2 = rhs[k + 2];
  return (b0 * (m[4] * m[8] - m[5] * m[7]) - m[1] * (b1 * m[8] - m[5] * b2) + m[2] * (b1 * m[7] - m[4] * b2)) / determinant;
}
