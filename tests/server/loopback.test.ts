import { describe, expect, it } from 'vitest';
import { isLoopbackAddress } from '../../server/loopback';

describe('isLoopbackAddress', () => {
  it('must accept the loopback range, ::1 and IPv4-mapped loopback', () => {
    for (const address of ['127.0.0.1', '127.5.6.7', '::1', '::ffff:127.0.0.1']) expect(isLoopbackAddress(address)).toBe(true);
  });
  it('must refuse other addresses and nothing at all', () => {
    for (const address of ['10.0.0.1', '192.168.1.20', '::ffff:10.1.2.3', 'fe80::1', '', undefined, 'localhost']) expect(isLoopbackAddress(address)).toBe(false);
  });
});
