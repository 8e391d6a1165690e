import { join } from 'node:path';
import { REPO_ROOT } from './appBuild';

/**
 * Where the browser tests save their screenshots: docs/screenshots/ (shown by the README and
 * docs/video-calls.md) when HOTEN_UPDATE_SCREENSHOTS=1, so `npm run screenshots` refreshes the
 * documentation; otherwise tests/.tmp/screenshots/, so an ordinary test run leaves the
 * committed pictures alone.
 */
export const SCREENSHOT_FOLDER = process.env.HOTEN_UPDATE_SCREENSHOTS === '1' ? join(REPO_ROOT, 'docs/screenshots') : join(REPO_ROOT, 'tests/.tmp/screenshots');
