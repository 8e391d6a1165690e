/**
 * The methods of one evaluation run, in report order: the synthesis, the contract's three
 * baselines (../shared/spec/evaluation.md) and this project's `standing` (docs/evaluation.md,
 * Privacy mode).
 */
export const METHOD_NAMES = ['synthesis', 'raw', 'hold', 'rest', 'standing'] as const;
export type MethodName = (typeof METHOD_NAMES)[number];
