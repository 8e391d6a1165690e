/** Where a bone's or joint's value came from, for the overlay (paper figure 3). */
export const SOURCE_SENSOR = 0;
export const SOURCE_REPLACED = 1;
export const SOURCE_NEVER_SENSED = 2;
