/** The download buttons of the pages in a browser test: click, check the file name offered, read the file. */
import { readFileSync } from 'node:fs';
import { expect } from 'vitest';
import type { Page } from 'playwright-core';

/** Clicks the download button `testId`, checks the file name offered and returns the file's text. */
export async function downloaded(page: Page, testId: string, name: string): Promise<string> {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testId}"]`)]);
  expect(download.suggestedFilename()).toBe(name);
  return readFileSync((await download.path())!, 'utf8');
}
