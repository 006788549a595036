/**
 * File upload control with an error panel. Files are checked for size (default limit 50 MB) and type
 * (extension) before they are read; the handler's errors are shown as text (never as HTML). When a file is
 * rejected the page keeps its previous data: the handler is only called for a file that passed the checks,
 * and a handler should validate completely before it replaces anything.
 */

/** Default size limit [bytes]: 50 MB. */
export const MAX_UPLOAD_BYTES = 50 * 1024 * 1024;

/** Options of {@link createUpload}. */
export interface UploadOptions {
  /** Button label, e.g. `Add a ship spec (.json)`. */
  label: string;
  /** Accepted extensions with the dot, lower case, e.g. `['.json']`. */
  accept: readonly string[];
  /** Size limit [bytes]; default {@link MAX_UPLOAD_BYTES}. */
  maxBytes?: number;
  /**
   * Reads the accepted file; throw to reject it (the message is shown). Return a success message, nothing, or
   * `{ message, warnings }` when the file was read with warnings (shown below the message, in the warning style).
   */
  onFile: (text: string, fileName: string) => UploadResult | Promise<UploadResult>;
  /** `data-testid` of the file input; default `upload`. */
  testId?: string;
}

/** What an upload handler returns: a success message, nothing, or a message with the reader's warnings. */
export type UploadResult = void | string | { message: string; warnings: readonly string[] };

/** What {@link createUpload} returns. */
export interface Upload {
  /** The control (append it to a panel). */
  readonly element: HTMLDivElement;
  /** The file input (tests set files on it). */
  readonly input: HTMLInputElement;
  /** Shows an error text. */
  showError(message: string): void;
  /** Shows a success text. */
  showMessage(message: string): void;
  /** Resolves when the last selected file has been handled (accepted or rejected). */
  settled(): Promise<void>;
}

/** Checks a file's name and size; returns an error sentence, or undefined when it may be read. */
export function checkUpload(file: { name: string; size: number }, accept: readonly string[], maxBytes = MAX_UPLOAD_BYTES): string | undefined {
  const lower = file.name.toLowerCase();
  if (!accept.some((ext) => lower.endsWith(ext))) {
    return `${file.name}: not an accepted file type; choose a file ending in ${accept.join(', ')}.`;
  }
  if (file.size > maxBytes) {
    return `${file.name}: ${(file.size / 1048576).toFixed(1)} MB is larger than the ${(maxBytes / 1048576).toFixed(0)} MB limit; use a smaller file.`;
  }
  if (file.size === 0) return `${file.name}: the file is empty.`;
  return undefined;
}

/** Builds an upload control; messages appear in its own panel via `textContent`. */
export function createUpload(options: UploadOptions): Upload {
  const el = document.createElement('div');
  el.className = 'vh-upload';
  const label = document.createElement('label');
  label.className = 'vh-upload-label';
  label.textContent = options.label;
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = options.accept.join(',');
  input.dataset.testid = options.testId ?? 'upload';
  label.appendChild(input);
  const message = document.createElement('div');
  message.className = 'vh-message';
  message.setAttribute('role', 'status');
  message.dataset.testid = `${options.testId ?? 'upload'}-message`;
  el.append(label, message);
  const showError = (text: string): void => {
    message.className = 'vh-message vh-error';
    message.textContent = text;
  };
  const showMessage = (text: string): void => {
    message.className = 'vh-message vh-ok';
    message.textContent = text;
  };
  const showWarnings = (text: string, warnings: readonly string[]): void => {
    message.className = 'vh-message vh-warn';
    message.textContent = [text, ...warnings.map((w) => `Warning: ${w}`)].join('\n');
  };
  let last: Promise<void> = Promise.resolve();
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (!file) return;
    last = (async () => {
      const problem = checkUpload(file, options.accept, options.maxBytes);
      if (problem) {
        showError(problem);
        return;
      }
      try {
        const text = await file.text();
        const ok = await options.onFile(text, file.name);
        if (typeof ok === 'object' && ok.warnings.length > 0) showWarnings(ok.message, ok.warnings);
        else showMessage(typeof ok === 'string' ? ok : typeof ok === 'object' ? ok.message : `${file.name} loaded.`);
      } catch (e) {
        showError(e instanceof Error ? e.message : String(e));
      } finally {
        input.value = ''; // the same file can be chosen again
      }
    })();
  });
  return { element: el, input, showError, showMessage, settled: () => last };
}
