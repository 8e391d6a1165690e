/**
 * The bridge's logging: one concise line per event, to stderr. Frame contents are never
 * logged (they may hold joints that privacy mode hides); only counts and codes.
 */
export type Log = (line: string) => void;

/** Writes `[bridge] line` to stderr. */
export const stderrLog: Log = (line) => {
  process.stderr.write(`[bridge] ${line}\n`);
};

/**
 * Wraps a log for repeated events (a bad input line, a slow disk): the first `firstCount`
 * go through, then one line in every `every`, with the running total.
 */
export function createThrottledLog(log: Log, firstCount = 10, every = 1000): Log {
  let count = 0;
  return (line) => {
    count++;
    if (count <= firstCount) log(line);
    else if (count % every === 0) log(`${line} (${count} such messages so far)`);
    else if (count === firstCount + 1) log(`more messages like this are shown once every ${every}`);
  };
}
