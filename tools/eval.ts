/**
 * npm run eval -- [--json] [--without-truth] [--user ID|all] [--database FILE] RECORDING.skel.jsonl [MORE.skel.jsonl ...]
 * Runs each recording (with truth) frame by frame through the synthesis pipeline the browser
 * worker runs, and through the raw, hold and rest baselines, and scores them against truth
 * (../shared/spec/evaluation.md; docs/evaluation.md explains the numbers). --without-truth also
 * accepts recordings without truth (real takes): their truth-based fields are null, and every
 * method gets rejected_by_joint, longest_rejection_s, sensor_deviation_mm and input_jitter.
 * The first user of each frame is scored; --user ID scores the user with that id, --user all
 * every id on its own pipeline, reported under `users` (docs/evaluation.md).
 * With --json, one JSON object on stdout and nothing else; progress goes to stderr. Exit 0 when
 * every recording was scored; exit 2 with one line naming the file (and line) otherwise.
 */
import { runEvaluationCommand } from '../src/evaluation/evaluationCommand';
import { DEFAULT_DATABASE } from './repoPaths';

process.exitCode = await runEvaluationCommand(
  process.argv.slice(2),
  { stdout: (text) => process.stdout.write(text), stderr: (text) => process.stderr.write(text) },
  { database: DEFAULT_DATABASE },
);
