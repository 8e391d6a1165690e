import { LastSeenBaseline } from './lastSeenBaseline';

/**
 * `raw`: every present joint as it is, whatever its confidence (a joint at pc = 0 keeps the
 * meaningless position the tracker sent); a missing (null) joint keeps its last seen value, or
 * the neutral standing pose before it was ever seen.
 */
export class RawBaseline extends LastSeenBaseline {
  readonly name = 'raw' as const;

  protected acceptsConfidence(confidence: number): boolean {
    return confidence >= 0;
  }
}
