// Build-time HTML generators of the docs: Markdown (markdown-it with the site's rules), SVG plots and HTML helpers escape their input
// and place data where the axes say.
import { describe, expect, it } from 'vitest';
import { resolve } from 'node:path';
import { builtPageLink, markdownToHtml } from '../../tools/docs/markdown.js';
import { niceTicks, svgPlot } from '../../tools/docs/svgPlot.js';
import { escapeHtml, table, tag } from '../../tools/docs/html.js';
import { createGenerators } from '../../tools/docs/plugin.js';

const root = resolve(import.meta.dirname, '../..');

describe('markdownToHtml (markdown-it with the site rules)', () => {
  it('renders headings with ids, lists, tables, code and inline marks, escaping raw HTML', () => {
    const html = markdownToHtml([
      '# Title <b>x</b>',
      '',
      'A `code` and **bold** [link](CONVENTIONS.md#units) <script>alert(1)</script>',
      '',
      '- one',
      '  continued',
      '- two',
      '',
      '| a | b |',
      '| --- | --- |',
      '| 1 | `x<y` |',
      '',
      '```',
      'if (a < b) {}',
      '```',
    ].join('\n'));
    expect(html).toContain('<h1 id="title-b-x-b">Title &lt;b&gt;x&lt;/b&gt;</h1>');
    expect(html).toContain('<p>A <code>code</code> and <strong>bold</strong> <a href="./conventions.html#units">link</a> &lt;script&gt;alert(1)&lt;/script&gt;</p>');
    expect(html).toContain('<ul>\n<li>one\ncontinued</li>\n<li>two</li>\n</ul>');
    expect(html.replace(/\n/g, '')).toContain('<table><thead><tr><th>a</th><th>b</th></tr></thead><tbody><tr><td>1</td><td><code>x&lt;y</code></td></tr></tbody></table>');
    expect(html).toContain('<pre class="code"><code>if (a &lt; b) {}</code></pre>');
    expect(html).not.toMatch(/<script/);
  });
  it('does not make links of schemes that run or embed code', () => {
    for (const href of ['javascript:alert(1)', 'vbscript:x', 'data:text/html,hi']) {
      const html = markdownToHtml(`[x](${href})`);
      expect(html, href).not.toMatch(/<a\s/);
    }
    expect(markdownToHtml('[y](https://example.org/a)')).toBe('<p><a href="https://example.org/a">y</a></p>\n');
  });
  it('points links to the Markdown sources at the built pages, and shifts heading levels on request', () => {
    expect(builtPageLink('CONVENTIONS.md')).toBe('./conventions.html');
    expect(builtPageLink('./ARCHITECTURE.md#layers')).toBe('./ARCHITECTURE.html#layers');
    expect(builtPageLink('https://x.org/a.md')).toBe('https://x.org/a.md');
    expect(markdownToHtml('## Units and frames', { headingOffset: 1 })).toBe('<h3 id="units-and-frames">Units and frames</h3>\n');
  });
  it('builds the conventions page from docs/CONVENTIONS.md, and the API page has no home-made marker left', () => {
    const generate = createGenerators(root);
    const html = generate('markdown', ['docs/CONVENTIONS.md'], 'conventions.html');
    expect(html).toContain('<h1 id="conventions">Conventions</h1>');
    expect(html).toContain('<h2 id="converting-from-other-programs">Converting from other programs</h2>');
    expect(html.match(/<table>/g)?.length).toBeGreaterThanOrEqual(1);
    expect(html).toMatch(/<blockquote>\s*<p>Source: /);
    expect(html).not.toMatch(/<script|\sstyle="/);
    expect(() => generate('api', [], 'api.html')).toThrow(/unknown marker/);
  });
});

describe('svgPlot', () => {
  it('chooses round ticks that cover the range', () => {
    expect(niceTicks(0, 10)).toEqual([0, 2, 4, 6, 8, 10]);
    expect(niceTicks(-180, 180, 4)).toEqual([-200, -100, 0, 100, 200].filter((t) => t >= -180 && t <= 180));
    const t = niceTicks(0.013, 0.087);
    expect(t[0]).toBeGreaterThanOrEqual(0.013);
    expect(t[t.length - 1]).toBeLessThanOrEqual(0.087);
  });
  it('maps the data corners to the plot corners and escapes labels', () => {
    const svg = svgPlot({ title: 'a<b', xLabel: 'x', yLabel: 'y', width: 266, height: 166, xRange: [0, 10], yRange: [0, 1], series: [{ label: '<i>', x: [0, 10], y: [0, 1], color: '#ff0000' }] });
    // plot area 266 − 66 − 12 = 188 wide, 166 − 26 − 40 = 100 high: (0, 0) → (0, 100), (10, 1) → (188, 0)
    expect(svg).toContain('d="M0.0 100.0L188.0 0.0"');
    expect(svg).toContain('a&lt;b');
    expect(svg).toContain('&lt;i&gt;');
    expect(svg).not.toMatch(/style=/);
  });
  it('raises a TeX-style ^{…} in a title as a superscript instead of printing it', () => {
    const svg = svgPlot({ title: 'RAO phase (lead, e^{+iωt})', xLabel: 'x', yLabel: 'y', xRange: [0, 1], yRange: [0, 1], series: [] });
    expect(svg).not.toContain('^{');
    expect(svg).toContain('(lead, e<tspan dy="-4" font-size="9">+iωt</tspan><tspan dy="4">\u200b</tspan>)</text>');
    expect(svg).toContain('aria-label="RAO phase (lead, e^(+iωt))"');
  });
});

describe('html helpers', () => {
  it('escapes text and attributes', () => {
    expect(escapeHtml(`<a href="x">'&'</a>`)).toBe('&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;');
    expect(tag('a', { href: '"><script>', hidden: true, skip: undefined }, 'x')).toBe('<a href="&quot;&gt;&lt;script&gt;" hidden>x</a>');
    expect(table(['<h>'], [['<td>']])).toBe('<table><thead><tr><th scope="col">&lt;h&gt;</th></tr></thead><tbody><tr><td><td></td></tr></tbody></table>');
  });
});
