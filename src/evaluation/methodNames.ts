/** The methods of one evaluation run, in report order: the synthesis and the three baselines. */
export const METHOD_NAMES = ['synthesis', 'raw', 'hold', 'rest'] as const;
export type MethodName = (typeof METHOD_NAMES)[number];
