import { resourceUsage } from 'node:process';
import { getHeapStatistics, setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { createRng, deriveSeed, type Rng } from '../../src/math/rng';

/**
 * What the fuzzers share: a seeded stream per case, mutations of bytes and of JSON, the check
 * that a failure is the module's coded error, and the memory measurements.
 *
 * Every case draws from its own stream, derived from the run's seed and the case's index, so
 * one failing case can be replayed alone: the failure message names the seed and the index,
 * HOTEN_FUZZ_SEED=<seed> reruns the same cases and HOTEN_FUZZ_CASE=<index> only that one.
 */

/** The run's seed: fixed, so CI runs the same cases every time; HOTEN_FUZZ_SEED picks others. */
export const FUZZ_SEED = Number(process.env.HOTEN_FUZZ_SEED ?? 0x5eed) >>> 0;

/** The one case to run (HOTEN_FUZZ_CASE), or undefined for all of them. */
export const ONLY_CASE = process.env.HOTEN_FUZZ_CASE === undefined ? undefined : Number(process.env.HOTEN_FUZZ_CASE);

/** The indices to run: 0 … count − 1, or only HOTEN_FUZZ_CASE. */
export function caseIndices(count: number): number[] {
  return ONLY_CASE === undefined ? Array.from({ length: count }, (_, index) => index) : [ONLY_CASE];
}

/** The random stream of case `index` of the fuzzer `fuzzer`. */
export function caseRng(fuzzer: string, index: number, seed = FUZZ_SEED): Rng {
  return createRng(deriveSeed(seed, `${fuzzer}#${index}`));
}

/** Names a case in a failure message, with how to run it again. */
export function caseLabel(fuzzer: string, index: number, what: string, seed = FUZZ_SEED): string {
  return `${fuzzer} case ${index} (${what}; HOTEN_FUZZ_SEED=${seed} HOTEN_FUZZ_CASE=${index} reruns it)`;
}

/**
 * Unsigned 32-bit values that break length arithmetic: zero, one, the sign and wrap edges, and
 * values whose product with a small count wraps 2^32 (0x40000000 × 4, 0x55555556 × 3 …).
 */
export const EDGE_U32: readonly number[] = [
  0, 1, 2, 3, 4, 7, 8, 15, 16, 23, 24, 63, 64, 65, 127, 128, 255, 256, 4095, 4096, 0x7fff, 0x8000, 0xffff, 0x10000, 0x00ffffff, 0x01000000,
  0x0ccccccd, 0x15555556, 0x20000000, 0x2aaaaaab, 0x40000000, 0x55555556, 0x7ffffff8, 0x7fffffff, 0x80000000, 0x80000001, 0xfffffff8, 0xfffffffe, 0xffffffff,
];

/**
 * Edits a byte array in place and undoes the edits afterwards, so a large input (the shipped
 * segments.bin) is mutated without a copy per case. Writes past the end are dropped.
 */
export interface ByteEditor {
  readonly bytes: Uint8Array;
  /** Writes `data` at `offset`. */
  write(offset: number, data: ArrayLike<number>): void;
  setByte(offset: number, value: number): void;
  setU32(offset: number, value: number): void;
  /** Copies `length` bytes from `from` to `to` (the ranges may overlap). */
  copy(from: number, to: number, length: number): void;
  /** Restores every byte written since the last undo. */
  undo(): void;
}

/** Creates the editor for `bytes`. */
export function createByteEditor(bytes: Uint8Array): ByteEditor {
  const saved: Array<{ offset: number; original: Uint8Array }> = [];
  const write = (offset: number, data: ArrayLike<number>): void => {
    const start = Math.max(0, offset);
    const end = Math.min(bytes.length, offset + data.length);
    if (start >= end) return;
    saved.push({ offset: start, original: bytes.slice(start, end) });
    for (let at = start; at < end; at++) bytes[at] = data[at - offset] & 0xff;
  };
  return {
    bytes,
    write,
    setByte: (offset, value) => write(offset, [value]),
    setU32: (offset, value) => write(offset, [value & 0xff, (value >>> 8) & 0xff, (value >>> 16) & 0xff, value >>> 24]),
    copy: (from, to, length) => write(to, bytes.slice(from, from + length)),
    undo() {
      for (let k = saved.length - 1; k >= 0; k--) bytes.set(saved[k].original, saved[k].offset);
      saved.length = 0;
    },
  };
}

/** Flips `count` random bits of `editor.bytes` in [from, to). */
export function flipBits(editor: ByteEditor, rng: Rng, count: number, from = 0, to = editor.bytes.length): void {
  for (let k = 0; k < count; k++) {
    const at = rng.int(from, Math.max(from, to - 1));
    editor.setByte(at, editor.bytes[at] ^ (1 << rng.int(0, 7)));
  }
}

/** JSON values of the wrong type, size or range for most fields. */
export const ODD_VALUES: readonly unknown[] = [
  null, true, false, 0, -0, -1, 1, 0.5, -0.5, 1.5, 2, 7, 15, 16, 255, 65536, 2 ** 31, 2 ** 32, 2 ** 53, 2 ** 53 + 2, -(2 ** 53), 1e308, -1e308, 5e-324,
  '', 'x', '0', '1', 'null', 'NaN', '__proto__', 'constructor', '\u0000', '\ud800', 'tracked', 'data:,', 'missing.png', 'https://example.invalid/a.bin',
  [], [null], [0], [[[]]], [1, 2, 3], new Array(16).fill(0), {}, { index: 0 }, { __proto__: null }, { length: 3 },
];

/** Text that JSON.parse turns into numbers it cannot hold, or refuses: for splicing into JSON text. */
export const NUMBER_TEXTS: readonly string[] = ['1e400', '-1e400', '1e-400', 'NaN', 'Infinity', '-Infinity', '1e308', '-0', '0x10', '01', '1.', '.5', '+1', '9007199254740993', '123456789012345678901234567890'];

/** `depth` nested arrays around `inner`: '[[[0]]]'. */
export function nestedArrays(depth: number, inner = '0'): string {
  return '['.repeat(depth) + inner + ']'.repeat(depth);
}

/** `depth` nested objects around `inner`: '{"a":{"a":0}}'. */
export function nestedObjects(depth: number, inner = '0'): string {
  return '{"a":'.repeat(depth) + inner + '}'.repeat(depth);
}

type Container = Record<string, unknown> | unknown[];

/** Every place in a JSON value where a value sits (parent and key), depth-first, at most `limit`. */
function jsonSlots(value: unknown, limit = 5000): Array<{ parent: Container; key: string | number }> {
  const slots: Array<{ parent: Container; key: string | number }> = [];
  const stack: unknown[] = [value];
  while (stack.length > 0 && slots.length < limit) {
    const current = stack.pop();
    if (Array.isArray(current)) {
      current.forEach((child, key) => {
        slots.push({ parent: current, key });
        stack.push(child);
      });
    } else if (typeof current === 'object' && current !== null) {
      for (const [key, child] of Object.entries(current)) {
        slots.push({ parent: current as Record<string, unknown>, key });
        stack.push(child);
      }
    }
  }
  return slots;
}

/**
 * One random structural change to `value` (changed in place; pass a copy): a value replaced by
 * an odd one or by a neighbour's, a number nudged past its range, a key removed or added, an
 * array cut, grown or reordered.
 */
export function mutateJson(value: unknown, rng: Rng): void {
  const slots = jsonSlots(value);
  if (slots.length === 0) return;
  const { parent, key } = rng.pick(slots);
  const current = (parent as Record<string | number, unknown>)[key];
  const set = (next: unknown): void => {
    (parent as Record<string | number, unknown>)[key] = next;
  };
  switch (rng.int(0, 9)) {
    case 0:
    case 1:
      return set(structuredClone(rng.pick(ODD_VALUES)));
    case 2:
      if (typeof current === 'number') return set(rng.pick([current + 1, current - 1, -current, current * 2 ** 20, current + 2 ** 32, Math.floor(current / 2), current + 0.5]));
      return set(structuredClone(rng.pick(ODD_VALUES)));
    case 3:
      if (Array.isArray(parent)) parent.splice(key as number, 1);
      else delete parent[key as string];
      return;
    case 4:
      if (Array.isArray(current) && current.length > 0) current.length = rng.int(0, current.length - 1);
      else if (Array.isArray(current)) current.push(structuredClone(rng.pick(ODD_VALUES)));
      else set([current]);
      return;
    case 5:
      if (Array.isArray(current) && current.length > 0) {
        const times = rng.int(1, 4);
        for (let k = 0; k < times; k++) current.push(structuredClone(current[rng.int(0, current.length - 1)]));
      } else set(structuredClone(rng.pick(ODD_VALUES)));
      return;
    case 6:
      if (Array.isArray(current) && current.length > 1) {
        const a = rng.int(0, current.length - 1);
        const b = rng.int(0, current.length - 1);
        [current[a], current[b]] = [current[b], current[a]];
      } else set(structuredClone((rng.pick(slots).parent as Record<string | number, unknown>)[rng.pick(slots).key]));
      return;
    case 7: {
      const other = rng.pick(slots);
      return set(structuredClone((other.parent as Record<string | number, unknown>)[other.key]));
    }
    case 8:
      if (!Array.isArray(parent)) parent[rng.pick(['extra', '__proto__', 'constructor', 'toString', 'extensions', 'extras'])] = structuredClone(rng.pick(ODD_VALUES));
      else parent.push(structuredClone(rng.pick(ODD_VALUES)));
      return;
    default:
      if (typeof current === 'number' && Number.isInteger(current)) return set(rng.pick(EDGE_U32));
      return set(structuredClone(rng.pick(ODD_VALUES)));
  }
}

/** One random change to JSON text: a cut, a flipped, removed or doubled character, a number that overflows, deep nesting. */
export function mutateJsonText(text: string, rng: Rng): string {
  const at = rng.int(0, text.length);
  switch (rng.int(0, 7)) {
    case 0:
      return text.slice(0, at);
    case 1:
      return text.slice(0, at) + String.fromCharCode(text.charCodeAt(at) ^ (1 << rng.int(0, 6))) + text.slice(at + 1);
    case 2:
      return text.slice(0, at) + text.slice(at + rng.int(1, 8));
    case 3: {
      const length = rng.int(1, 40);
      return text.slice(0, at) + text.slice(at, at + length) + text.slice(at);
    }
    case 4: {
      // Replace one number with text JSON cannot hold as a finite double (or refuses).
      const numbers = [...text.matchAll(/-?\d+(\.\d+)?([eE][-+]?\d+)?/g)];
      if (numbers.length === 0) return text;
      const match = rng.pick(numbers);
      return text.slice(0, match.index) + rng.pick(NUMBER_TEXTS) + text.slice((match.index ?? 0) + match[0].length);
    }
    case 5:
      return text.slice(0, at) + rng.pick(['\u0000', '\ud800', '\r', '\n', '\u2028', '\ufeff', '"', '\\', ',', ':', '}', ']', '{', '[']) + text.slice(at);
    case 6: {
      // Deep nesting where a value starts.
      const starts = [...text.matchAll(/[:[,]/g)];
      if (starts.length === 0) return text;
      const match = rng.pick(starts);
      const depth = rng.pick([64, 1000, 20_000]);
      const position = (match.index ?? 0) + 1;
      return text.slice(0, position) + (rng.next() < 0.5 ? nestedArrays(depth) : nestedObjects(depth)) + text.slice(position).replace(/^[^,\]}]*/, '');
    }
    default:
      return text.slice(0, at) + text.slice(at).replace(/"[^"]*"/, `"${'x'.repeat(rng.pick([1000, 100_000]))}"`);
  }
}

/** A failure found by a fuzzer: the case and what went wrong. */
export interface FuzzFinding {
  readonly label: string;
  readonly problem: string;
}

/** Null when `error` is an instance of `errorClass` with one of `codes`; else what it is instead. */
export function notCodedError(error: unknown, errorClass: abstract new (...args: never[]) => Error & { code: string }, codes: readonly string[]): string | null {
  if (!(error instanceof errorClass)) {
    const name = error instanceof Error ? `${error.name}: ${error.message}` : `a thrown ${typeof error} ${String(error)}`;
    return `threw ${name.slice(0, 300)} instead of a ${errorClass.name}${whereThrown(error)}`;
  }
  if (!codes.includes(error.code)) return `threw ${errorClass.name} with the undocumented code ${error.code}`;
  if (error.message.length < 10) return `threw ${errorClass.name} ${error.code} with the message "${error.message}", which says nothing`;
  return null;
}

/** " (at file:line)" of the first stack frame of an unexpected error, or ''. */
export function whereThrown(error: unknown): string {
  const frame = error instanceof Error ? error.stack?.split('\n').find((line) => line.trimStart().startsWith('at ')) : undefined;
  return frame === undefined ? '' : ` (${frame.trim().replace(/^at /, 'at ').slice(0, 200)})`;
}

/** The findings as one assertion message: how many of each kind (numbers left out), then the first few in full. */
export function describeFindings(findings: readonly FuzzFinding[]): string {
  const kinds = new Map<string, number>();
  for (const finding of findings) {
    const kind = finding.problem.replace(/\d+(\.\d+)?/g, 'N').slice(0, 160);
    kinds.set(kind, (kinds.get(kind) ?? 0) + 1);
  }
  const summary = [...kinds].sort((a, b) => b[1] - a[1]).map(([kind, count]) => `${count} × ${kind}`);
  const examples = findings.slice(0, 8).map((finding) => `${finding.label}: ${finding.problem}`);
  return `${findings.length} findings\n${summary.join('\n')}\nfirst ones:\n${examples.join('\n')}\n`;
}

/** Runs a full garbage collection (V8's gc, exposed for this process). */
function collectGarbage(): void {
  setFlagsFromString('--expose-gc');
  (runInNewContext('gc') as () => void)();
}

/** Heap, ArrayBuffer and peak resident memory, bytes. */
export interface MemoryReading {
  readonly heapUsed: number;
  readonly arrayBuffers: number;
  /** Largest resident set the process has had so far. */
  readonly peakRss: number;
}

/**
 * Memory once garbage is collected: two full collections with a turn of the event loop
 * between them, since V8 frees ArrayBuffer memory after the collection that finds it dead.
 */
export async function settledMemory(): Promise<MemoryReading> {
  collectGarbage();
  await new Promise((done) => setImmediate(done));
  collectGarbage();
  const usage = process.memoryUsage();
  return { heapUsed: usage.heapUsed, arrayBuffers: usage.arrayBuffers, peakRss: resourceUsage().maxRSS * 1024 };
}

/** "heap +1.20 MiB, ArrayBuffers +0.00 MiB, peak RSS +52.1 MiB" between two readings. */
export function memoryGrowth(before: MemoryReading, after: MemoryReading): string {
  const mib = (bytes: number, digits: number): string => `${bytes >= 0 ? '+' : ''}${(bytes / MIB).toFixed(digits)} MiB`;
  return `heap ${mib(after.heapUsed - before.heapUsed, 2)}, ArrayBuffers ${mib(after.arrayBuffers - before.arrayBuffers, 2)}, peak RSS ${mib(after.peakRss - before.peakRss, 1)}`;
}

/**
 * Bytes V8 holds outside its heap now (ArrayBuffer and typed array memory, mostly): cheap
 * enough to read around every case, unlike process.memoryUsage(), which also reads the RSS.
 */
export function externalBytes(): number {
  return getHeapStatistics().external_memory;
}

export const MIB = 1024 * 1024;

/** Wall-clock and CPU seconds since `start`, e.g. "8.41 s (CPU 7.90 s)": the CPU time does not depend on what else the machine runs. */
export function elapsed(start: { wall: number; cpu: NodeJS.CpuUsage }): string {
  const cpu = process.cpuUsage(start.cpu);
  return `${((performance.now() - start.wall) / 1000).toFixed(2)} s (CPU ${((cpu.user + cpu.system) / 1e6).toFixed(2)} s)`;
}

/** The start of a timing for `elapsed`. */
export function startTiming(): { wall: number; cpu: NodeJS.CpuUsage } {
  return { wall: performance.now(), cpu: process.cpuUsage() };
}
