import { describe, expect, it } from 'vitest';
import { FailedAttempts } from '../../server/FailedAttempts';

describe('FailedAttempts', () => {
  it('must block an address after the limit within the window, and only that address, until the window passes', () => {
    const attempts = new FailedAttempts(3, 60_000);
    for (const at of [0, 1000, 2000]) {
      expect(attempts.blockedFor('10.0.0.5', at)).toBe(0);
      attempts.note('10.0.0.5', at);
    }
    expect(attempts.blockedFor('10.0.0.5', 2500)).toBe(57_500);
    expect(attempts.blockedFor('10.0.0.6', 2500)).toBe(0);
    expect(attempts.blockedFor('10.0.0.5', 60_000)).toBe(0);
  });

  it('must forget failures older than the window', () => {
    const attempts = new FailedAttempts(2, 1000);
    attempts.note('a', 0);
    attempts.note('a', 1500);
    expect(attempts.blockedFor('a', 1600)).toBe(0);
  });

  it('must track at most maxAddresses, forgetting the stalest first', () => {
    const attempts = new FailedAttempts(1, 60_000, 100);
    for (let i = 0; i < 1000; i++) attempts.note(`10.0.${i >> 8}.${i & 255}`, i);
    expect(attempts.size).toBe(100);
    expect(attempts.blockedFor('10.0.3.231', 1000)).toBeGreaterThan(0);
    expect(attempts.blockedFor('10.0.0.0', 1000)).toBe(0);
  });
});
