import { describe, expect, it } from 'vitest';
import { niteOptionsFromEnv } from '../../../server/nite2/niteSourceOptions';

describe('niteOptionsFromEnv', () => {
  it('must default to no mirror, no side swap and NiTE\'s own smoothing', () => {
    expect(niteOptionsFromEnv({})).toEqual({ mirror: false, swapSides: false });
  });

  it('must read HOTEN_NITE_MIRROR, HOTEN_NITE_SWAP_SIDES and HOTEN_NITE_SMOOTHING', () => {
    expect(niteOptionsFromEnv({ HOTEN_NITE_MIRROR: '1', HOTEN_NITE_SWAP_SIDES: 'on', HOTEN_NITE_SMOOTHING: '0.25' })).toEqual({
      mirror: true,
      swapSides: true,
      smoothing: 0.25,
    });
    expect(niteOptionsFromEnv({ HOTEN_NITE_MIRROR: 'false', HOTEN_NITE_SWAP_SIDES: '0' })).toEqual({ mirror: false, swapSides: false });
  });

  it('must reject values it does not understand with SOURCE_INVALID naming the variable', () => {
    expect(() => niteOptionsFromEnv({ HOTEN_NITE_MIRROR: 'maybe' })).toThrow(expect.objectContaining({ code: 'SOURCE_INVALID', message: expect.stringContaining('HOTEN_NITE_MIRROR') }));
    expect(() => niteOptionsFromEnv({ HOTEN_NITE_SMOOTHING: '2' })).toThrow(expect.objectContaining({ code: 'SOURCE_INVALID', message: expect.stringContaining('HOTEN_NITE_SMOOTHING') }));
  });
});
