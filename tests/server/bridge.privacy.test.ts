import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodeServerMessage } from '../../src/protocol/decodeServerMessage';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import { startBridge, type BridgeHandle } from '../../server/bridge';
import { createReplaySource } from '../../server/sources/ReplaySource';
import { connectClient, createMemoryLog } from './bridgeTestKit';

const FIXTURE = 'tests/fixtures/tiny/tiny.skel.jsonl';

/** Every number of the hidden joints (8..14) in the fixture that no visible joint also uses. */
function hiddenNumbers(): number[] {
  const { frames } = parseRecordingText(readFileSync(FIXTURE, 'utf8'));
  const hidden = new Set<number>();
  const visible = new Set<number>();
  for (const frame of frames) {
    for (const user of frame.users) {
      user.joints.forEach((joint, j) => joint?.forEach((value) => (j >= 8 ? hidden : visible).add(value)));
    }
  }
  return [...hidden].filter((value) => !visible.has(value) && !Number.isInteger(value));
}

describe('bridge with --privacy', () => {
  let bridge: BridgeHandle;
  beforeAll(async () => {
    bridge = await startBridge({ port: 0, source: createReplaySource(FIXTURE), privacy: true, log: createMemoryLog().log });
  });
  afterAll(() => bridge.close());

  it('must send no hidden joint value on the wire', async () => {
    const secrets = hiddenNumbers();
    expect(secrets.length).toBeGreaterThan(20);
    const client = await connectClient(bridge.socketUrl);
    // 12 frames span more than two loops of the 5-frame fixture.
    await client.waitFor(() => client.messages.filter((message) => message.type === 'frame').length >= 12);
    client.ws.close();
    const raw = client.texts.join('\n');
    const hello = decodeServerMessage(client.texts[0]);
    expect(hello).toMatchObject({ ok: true, message: { type: 'hello', privacy: true, room: 'default' } });
    for (const text of client.texts.slice(1)) {
      const decoded = decodeServerMessage(text);
      expect(decoded.ok).toBe(true);
      if (!decoded.ok || decoded.message.type !== 'frame') continue;
      for (const user of decoded.message.frame.users) {
        for (let j = 8; j < 15; j++) expect(user.joints[j]).toBeNull();
        for (let j = 0; j < 8; j++) expect(user.joints[j]).not.toBeNull();
      }
    }
    for (const value of secrets) {
      const pattern = new RegExp(`(?<![0-9.])${String(value).replace('.', '\\.').replace('-', '\\-')}(?![0-9])`);
      expect(pattern.test(raw), `hidden value ${value} on the wire`).toBe(false);
    }
    expect(raw).not.toContain('truth');
  });
});
