import { describe, expect, it } from 'vitest';
import { markMilestone, whenMilestone } from '../../src/app/milestones';

describe('milestones', () => {
  it('must resolve a wait when the milestone is reached, and at once after that', async () => {
    const order: string[] = [];
    const first = whenMilestone('first-posed-frame').then(() => order.push('waited'));
    await Promise.resolve();
    expect(order).toEqual([]);
    markMilestone('first-posed-frame');
    await first;
    expect(order).toEqual(['waited']);
    await whenMilestone('first-posed-frame');
    expect(performance.getEntriesByName('hoten:first-posed-frame')).toHaveLength(1);
  });

  it('must mark each milestone once', () => {
    markMilestone('scene-ready');
    markMilestone('scene-ready');
    expect(performance.getEntriesByName('hoten:scene-ready')).toHaveLength(1);
  });
});
