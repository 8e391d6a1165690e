import { describe, expect, it } from 'vitest';
import { DEFAULT_SYNTHESIS_CONFIG, isValidConfigValue, MAX_HALF_LIFE, MAX_K, SYNTHESIS_CONFIG_RANGES } from '../../src/synthesis/synthesisConfig';
import { Synthesizer } from '../../src/synthesis/Synthesizer';
import { smallDatabase } from './synthesisTestKit';

describe('synthesisConfig', () => {
  it('must accept the defaults and the limits, and refuse what lies past them', () => {
    for (const key of ['privacy', 'k', 'halfLife'] as const) expect(isValidConfigValue(key, DEFAULT_SYNTHESIS_CONFIG[key])).toBe(true);
    expect(isValidConfigValue('k', 1)).toBe(true);
    expect(isValidConfigValue('k', MAX_K)).toBe(true);
    for (const k of [0, MAX_K + 1, 2.5, '10', Number.NaN]) expect(isValidConfigValue('k', k)).toBe(false);
    expect(isValidConfigValue('halfLife', MAX_HALF_LIFE)).toBe(true);
    for (const h of [0, -0.1, MAX_HALF_LIFE + 0.01, '0.1', Number.NaN]) expect(isValidConfigValue('halfLife', h)).toBe(false);
    expect(isValidConfigValue('privacy', 1)).toBe(false);
    expect(SYNTHESIS_CONFIG_RANGES.k).toBe(`a whole number from 1 to ${MAX_K}`);
  });

  it('must be the limits the Synthesizer enforces', () => {
    const synthesizer = new Synthesizer(smallDatabase());
    expect(() => synthesizer.configure({ k: MAX_K, halfLife: MAX_HALF_LIFE })).not.toThrow();
    expect(() => synthesizer.configure({ k: MAX_K + 1 })).toThrow(RangeError);
    expect(() => synthesizer.configure({ halfLife: MAX_HALF_LIFE * 1.01 })).toThrow(RangeError);
  });
});
