import { LastSeenBaseline } from './lastSeenBaseline';

/**
 * `hold`: a joint with pc > 0 as it is; a joint now null or at pc = 0 keeps the last value it had
 * with pc > 0, or the neutral standing pose before it ever had one.
 */
export class HoldBaseline extends LastSeenBaseline {
  readonly name = 'hold' as const;

  protected acceptsConfidence(confidence: number): boolean {
    return confidence > 0;
  }
}
