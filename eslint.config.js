// Lint rules that protect users: no HTML injection, no eval, no console output from library, page, CLI or test code
// (bench/ and tools/ print on purpose).
import tseslint from 'typescript-eslint';
import importX from 'eslint-plugin-import-x';
import { createTypeScriptImportResolver } from 'eslint-import-resolver-typescript';

// Layer order of src/ (docs/ARCHITECTURE.md): each folder imports only from itself and the layers below it.
// src/errors.ts and src/warnings.ts are a base every layer may import (and they import no layer); the entries
// src/index.ts and src/three/index.ts may import anything in their package (three may import the core).
const LAYERS = ['math', 'environment', 'ship', 'hydro', 'mooring', 'io', 'motion', 'simulation', 'twin', 'three'];
const layerZones = [
  ...LAYERS.slice(0, -1).map((layer, i) => ({
    target: `./src/${layer}`,
    from: LAYERS.slice(i + 1).map((above) => `./src/${above}`),
    message: `Layer rule: src/${layer}/ may import only from ${LAYERS.slice(0, i + 1).join(', ')} (and src/errors.ts, src/warnings.ts, src/channel.ts); see docs/ARCHITECTURE.md.`,
  })),
  {
    target: ['./src/errors.ts', './src/warnings.ts', './src/channel.ts'],
    from: LAYERS.map((layer) => `./src/${layer}`),
    message: 'Layer rule: src/errors.ts, src/warnings.ts and src/channel.ts are the base of every layer and import none of them.',
  },
  {
    target: './src/index.ts',
    from: './src/three',
    message: 'Layer rule: the core entry src/index.ts does not import three/ (that is the vessel-hydro/three entry).',
  },
];

const forbidden = [
  { selector: "MemberExpression[property.name='innerHTML']", message: 'innerHTML is forbidden: build nodes and use textContent.' },
  { selector: "MemberExpression[property.name='outerHTML']", message: 'outerHTML is forbidden: build nodes and use textContent.' },
  { selector: "CallExpression[callee.property.name='insertAdjacentHTML']", message: 'insertAdjacentHTML is forbidden.' },
  { selector: "NewExpression[callee.name='Function']", message: 'new Function is forbidden.' },
  { selector: "CallExpression[callee.name='Function']", message: 'Function() is forbidden.' },
  { selector: "CallExpression[callee.name='eval']", message: 'eval is forbidden.' },
  { selector: "CallExpression[callee.object.name='console']", message: 'No console output: report through onWarning or the page.' },
  // The same through computed names or the global object (el['innerHTML'], window.eval, new globalThis.Function).
  { selector: "MemberExpression[computed=true][property.value=/^(innerHTML|outerHTML|insertAdjacentHTML)$/]", message: 'innerHTML/outerHTML/insertAdjacentHTML are forbidden: build nodes and use textContent.' },
  { selector: "MemberExpression[object.name=/^(window|globalThis|self)$/][property.name='console']", message: 'No console output: report through onWarning or the page.' },
  { selector: "MemberExpression[object.name=/^(window|globalThis|self)$/][property.name=/^(eval|Function)$/]", message: 'eval and Function are forbidden, also through the global object.' },
  { selector: "CallExpression[callee.object.name='document'][callee.property.name=/^(write|writeln)$/]", message: 'document.write is forbidden: build nodes and use textContent.' },
  { selector: "CallExpression[callee.property.name='createContextualFragment']", message: 'createContextualFragment parses HTML: build nodes and use textContent.' },
  { selector: "CallExpression[callee.name=/^(setTimeout|setInterval)$/][arguments.0.type=/^(Literal|TemplateLiteral|BinaryExpression)$/]", message: 'A string passed to setTimeout/setInterval is evaluated: pass a function.' },
  { selector: "CallExpression[callee.property.name=/^(setTimeout|setInterval)$/][arguments.0.type=/^(Literal|TemplateLiteral|BinaryExpression)$/]", message: 'A string passed to setTimeout/setInterval is evaluated: pass a function.' },
];

export default tseslint.config(
  { ignores: ['dist/**', 'dist-site/**', 'node_modules/**', 'test-results/**', '**/*.min.js'] },
  {
    files: ['**/*.ts', '**/*.js'],
    languageOptions: { parser: tseslint.parser, ecmaVersion: 2022, sourceType: 'module' },
    plugins: { '@typescript-eslint': tseslint.plugin },
    rules: {},
  },
  {
    files: ['src/**/*.ts', 'cli/**/*.ts', 'examples/**/*.ts', 'examples/**/*.js'],
    rules: {
      'no-restricted-syntax': ['error', ...forbidden],
      'no-eval': 'error',
      'no-new-func': 'error',
      // console.* however it is reached (window.console, a destructured console).
      'no-console': 'error',
    },
  },
  {
    // Tests print nothing in a normal run: a number worth reading goes into an assertion message, or into an
    // opt-in report (tests/helpers/report.ts, or process.stdout.write behind an environment variable).
    files: ['tests/**/*.ts'],
    rules: { 'no-console': 'error' },
  },
  {
    // Benchmarks and the build/reference tools print their results on purpose.
    files: ['bench/**/*.ts', 'tools/**/*.ts', 'tools/**/*.mjs', 'tools/**/*.js'],
    rules: { 'no-console': 'off' },
  },
  {
    // The core never imports three, lil-gui or the DOM (ARCHITECTURE.md).
    files: ['src/**/*.ts'],
    ignores: ['src/three/**'],
    rules: {
      'no-restricted-imports': ['error', { patterns: ['three', 'three/*', 'lil-gui', 'uplot'] }],
      'no-restricted-globals': ['error', 'window', 'document', 'navigator', 'localStorage'],
    },
  },
  {
    // Layer rules (issue 13). import-x's no-restricted-paths resolves each import to its file (through the
    // TypeScript resolver, so `../ship/Ship.js` is src/ship/Ship.ts) and compares folders: one zone per layer is
    // the whole rule and it sees `import type`, `export … from` and dynamic imports too. A per-folder
    // `no-restricted-imports` would match import strings instead (`../ship/*`, `../../ship/*`, …) and would
    // replace the block above's three/lil-gui restriction in the same files, so it is not used here.
    files: ['src/**/*.ts'],
    plugins: { 'import-x': importX },
    settings: { 'import-x/resolver-next': [createTypeScriptImportResolver({ project: `${import.meta.dirname}/tsconfig.json` })] },
    rules: {
      'import-x/no-restricted-paths': ['error', { basePath: import.meta.dirname, zones: layerZones }],
    },
  },
  {
    // Pages are recipes a user can copy: they import the package's public entries only (ARCHITECTURE.md).
    files: ['examples/**/*.ts', 'examples/**/*.js'],
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [{
          group: ['**/src', '**/src/**', 'src/**'],
          message: "Pages import only the public entries 'vessel-hydro' and 'vessel-hydro/three'; if a page needs a name they do not export, make it a deliberate public export.",
        }],
      }],
    },
  },
);
