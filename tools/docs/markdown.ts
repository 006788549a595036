/**
 * Markdown → HTML for the pages built from the repository's Markdown (docs/CONVENTIONS.md), by markdown-it
 * (CommonMark + GFM tables). Raw HTML in the source is escaped (`html: false`) and markdown-it's own link check
 * drops `javascript:`, `vbscript:`, `file:` and non-image `data:` links. Three project rules on top:
 * headings get ids (slugs of their text) so pages can link to sections, fenced code is a `pre.code` block like
 * the other listings of the site, and links to the Markdown sources point at the built pages
 * (`CONVENTIONS.md#units` → `./conventions.html#units`).
 */
import MarkdownIt from 'markdown-it';

/** Anchor id of a heading: lower case, runs of non-word characters as one `-`, none at the ends. */
export function slug(text: string): string {
  return text.toLowerCase().replace(/[^\w]+/g, '-').replace(/^-|-$/g, '');
}

/** A repository Markdown link (`X.md`, `X.md#a`) as the link to its built page; other links unchanged. */
export function builtPageLink(href: string): string {
  return href.replace(/^(\.\/)?CONVENTIONS\.md/, './conventions.html').replace(/^([\w./-]+)\.md(#|$)/, '$1.html$2');
}

function createRenderer(headingOffset: number): ReturnType<typeof MarkdownIt> {
  const md = new MarkdownIt({ html: false, linkify: false, typographer: false });
  md.core.ruler.push('vessel-hydro-docs', (state) => {
    const tokens = state.tokens;
    for (let i = 0; i < tokens.length; i++) {
      const token = tokens[i]!;
      if (token.type === 'heading_open' || token.type === 'heading_close') {
        const level = Math.min(6, Number(token.tag.slice(1)) + headingOffset);
        token.tag = `h${level}`;
        if (token.type === 'heading_open') token.attrSet('id', slug(tokens[i + 1]?.content ?? ''));
      }
      for (const child of token.children ?? []) {
        if (child.type === 'link_open') child.attrSet('href', builtPageLink(String(child.attrGet('href') ?? '')));
      }
    }
  });
  md.renderer.rules.fence = (tokens, idx) => `<pre class="code"><code>${md.utils.escapeHtml(tokens[idx]!.content.replace(/\n$/, ''))}</code></pre>\n`;
  return md;
}

/** Renders Markdown to HTML; `headingOffset` shifts heading levels (1: `#` becomes `<h2>`). */
export function markdownToHtml(source: string, options: { headingOffset?: number } = {}): string {
  return createRenderer(options.headingOffset ?? 0).render(source);
}
