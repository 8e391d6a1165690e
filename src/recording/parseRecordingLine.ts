import { RecordingError, type RecordingLocation } from './RecordingError';
import type { RecordedFrame, RecordingHeader } from './recordingTypes';
import { validateFrame, validateHeader } from './validateRecording';

/**
 * Line-level parsing of skeleton-recording v1: one string in, one validated header or frame
 * out, or a RecordingError naming file, line and field. Pure (no Node imports).
 */

/**
 * Longest line the stream readers accept, bytes (1 MiB). A frame of the six users NiTE2 can
 * track, with truth, is about 15 KB; a longer line is refused before it is held in memory.
 */
export const MAX_RECORDING_LINE_BYTES = 1024 * 1024;

/** Where a line came from, plus the previous frame's `t` for the monotonic check. */
export interface LineContext extends RecordingLocation {
  previousT?: number;
}

export type ParsedLine = { kind: 'header'; header: RecordingHeader } | { kind: 'frame'; frame: RecordedFrame };

/**
 * Deepest nesting of arrays and objects in a line. A frame nests 6 levels (line, users, user,
 * truth, positions, position) and a header's extra values at most MAX_EXTRA_DEPTH; deeper
 * lines are refused before JSON.parse, which spends about 0.3 µs per level (a 1 MiB line of
 * '[' would take a third of a second).
 */
export const MAX_LINE_DEPTH = 64;

const OPEN_BRACKET = 0x5b;
const OPEN_BRACE = 0x7b;
const CLOSE_BRACKET = 0x5d;
const CLOSE_BRACE = 0x7d;
const QUOTE = 0x22;
const BACKSLASH = 0x5c;

/** Whether arrays and objects in the JSON text nest deeper than `limit` (brackets inside strings do not count). */
function nestsDeeperThan(text: string, limit: number): boolean {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    if (inString) {
      if (code === BACKSLASH) i++;
      else if (code === QUOTE) inString = false;
    } else if (code === QUOTE) inString = true;
    else if (code === OPEN_BRACKET || code === OPEN_BRACE) {
      if (++depth > limit) return true;
    } else if (code === CLOSE_BRACKET || code === CLOSE_BRACE) depth--;
  }
  return false;
}

function parseJsonLine(text: string, location: RecordingLocation): unknown {
  // A trailing '\r' is what a CRLF file leaves after splitting on '\n'; JSON treats it as space.
  if (text.trim() === '') throw new RecordingError('BAD_JSON', location, '', 'empty line; every line must be one JSON object');
  if (nestsDeeperThan(text, MAX_LINE_DEPTH)) throw new RecordingError('BAD_JSON', location, '', `arrays and objects nested deeper than ${MAX_LINE_DEPTH} levels; a frame needs 6`);
  try {
    return JSON.parse(text);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    throw new RecordingError('BAD_JSON', location, '', `not valid JSON (${detail})`);
  }
}

/** Parses and validates line 1 of a recording. Throws RecordingError (BAD_JSON, BAD_HEADER). */
export function parseHeaderLine(text: string, context: LineContext = { line: 1 }): RecordingHeader {
  return validateHeader(parseJsonLine(text, context), context);
}

/** Parses and validates one frame line. Throws RecordingError (BAD_JSON, BAD_FIELD, NOT_MONOTONIC). */
export function parseFrameLine(text: string, context: LineContext = {}): RecordedFrame {
  return validateFrame(parseJsonLine(text, context), context, { previousT: context.previousT });
}

/**
 * Parses a line that may be either the header or a frame (a stream whose first line may be
 * either): an object with a `format` key is taken as a header, anything else as a frame.
 */
export function parseRecordingLine(text: string, context: LineContext = {}): ParsedLine {
  const value = parseJsonLine(text, context);
  if (typeof value === 'object' && value !== null && !Array.isArray(value) && 'format' in value) {
    return { kind: 'header', header: validateHeader(value, context) };
  }
  return { kind: 'frame', frame: validateFrame(value, context, { previousT: context.previousT }) };
}

/**
 * Parses a whole recording held in memory (small files, the browser). Lines end with '\n';
 * one final newline is allowed. Throws the first RecordingError found.
 */
export function parseRecordingText(text: string, file?: string): { header: RecordingHeader; frames: RecordedFrame[] } {
  const lines = text.split('\n');
  if (lines.length > 1 && lines[lines.length - 1] === '') lines.pop();
  if (lines.length === 0 || (lines.length === 1 && lines[0] === '')) {
    throw new RecordingError('EMPTY', { file, line: 1 }, '', 'no header line; line 1 must be the header');
  }
  const header = parseHeaderLine(lines[0], { file, line: 1 });
  const frames: RecordedFrame[] = [];
  let previousT: number | undefined;
  for (let i = 1; i < lines.length; i++) {
    const frame = parseFrameLine(lines[i], { file, line: i + 1, previousT });
    previousT = frame.t;
    frames.push(frame);
  }
  return { header, frames };
}
