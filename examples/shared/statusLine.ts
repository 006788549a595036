/**
 * A HUD status line a page's `build` can set on every call: the line is added to the HUD the first time and
 * reused afterwards (so rebuilding a case never stacks lines).
 */
import type { Hud } from './hud.js';

/** One status line of a HUD. */
export class StatusLine {
  private setText: ((text: string) => void) | undefined;

  /** Shows `text` in the line, adding the line to `hud` on the first call. */
  show(hud: Hud, text: string): void {
    this.setText ??= hud.addStatus('');
    this.setText(text);
  }
}
