import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { PersonView } from './personView';

/**
 * The stats panel's line about the people on screen: per person (in slot order) the sensor's
 * user id, how many of the 15 joints were reliable and taken from the sensor, and the segment
 * that fills the rest; then how many the page left out. "–" when nobody is shown.
 */
export function describePeople(people: readonly PersonView[], truncated: number): string {
  const shown = people.filter((view) => !Number.isNaN(view.displayedAt)).sort((a, b) => a.slot - b.slot);
  if (shown.length === 0) return '–';
  const parts = shown.map((view) => {
    let reliable = 0;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) reliable += view.details.jointReliable[j];
    const segment = view.details.segment < 0 ? '–' : String(view.details.segment);
    return `#${view.userId} ${reliable}/${SENSOR_JOINT_COUNT} sensed, segment ${segment}`;
  });
  const left = truncated > 0 ? ` (+${truncated} farther away not shown)` : '';
  return `${shown.length}: ${parts.join('; ')}${left}`;
}
