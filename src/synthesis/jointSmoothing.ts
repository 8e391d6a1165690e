import { CausalPolynomialFilter, type CausalPolynomialSettings } from './causalPolynomialFilter';
import { OneEuroFilter, type OneEuroSettings } from './oneEuroFilter';

/**
 * One smoothing of the 15 sensor joints (positions in mm): an optional causal polynomial fit,
 * then One Euro stages in cascade. A joint is smoothed while it is reliable; one that is not
 * restarts (its next reliable sample passes through), so a replaced joint's history never leaks
 * into its return. Preallocated; filter() allocates nothing.
 */
export interface JointSmoothingSettings {
  /** The fit applied first, or null for none. */
  readonly polynomial: CausalPolynomialSettings | null;
  /** Settings of each One Euro stage, and how many stages. */
  readonly oneEuro: OneEuroSettings;
  readonly stages: number;
}

export class JointSmoothing {
  private readonly polynomial: CausalPolynomialFilter | null;
  private readonly stages: OneEuroFilter[];
  /** Time of the samples for the polynomial fit, seconds since the last reset. */
  private seconds = 0;

  private readonly oneEuro: OneEuroSettings;

  constructor(points: number, settings: JointSmoothingSettings) {
    this.oneEuro = { ...settings.oneEuro };
    this.polynomial = settings.polynomial === null ? null : new CausalPolynomialFilter(points, settings.polynomial);
    this.stages = Array.from({ length: settings.stages }, () => new OneEuroFilter(points, { ...settings.oneEuro }));
  }

  /**
   * Scales the One Euro stages' cutoffs (minCutoff and beta) by `scale` from their settings:
   * below 1 smooths more (a noisier sensor), above 1 less.
   */
  setCutoffScale(scale: number): void {
    for (const stage of this.stages) {
      stage.settings.minCutoff = this.oneEuro.minCutoff * scale;
      stage.settings.beta = this.oneEuro.beta * scale;
    }
  }

  /** Forgets every joint. */
  reset(): void {
    this.polynomial?.reset();
    for (const stage of this.stages) stage.reset();
    this.seconds = 0;
  }

  /** Advances the clock by dt seconds; call once per frame before filter(). */
  advance(dt: number): void {
    this.seconds += dt;
  }

  /**
   * Writes the smoothed point `index` of `input` ([n×3] mm) to `output` when `reliable`, else
   * copies it and restarts that point's filters.
   */
  filter(index: number, input: ArrayLike<number>, output: Float32Array, dt: number, reliable: boolean): void {
    if (!reliable) {
      this.polynomial?.reset(index);
      for (const stage of this.stages) stage.reset(index);
      for (let c = 0; c < 3; c++) output[index * 3 + c] = input[index * 3 + c];
      return;
    }
    let source: ArrayLike<number> = input;
    if (this.polynomial !== null) {
      this.polynomial.filter(index, input, output, this.seconds);
      source = output;
    }
    for (const stage of this.stages) {
      stage.filter(index, source, output, dt);
      source = output;
    }
  }
}
