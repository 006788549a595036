// Writes tests/fixtures/study/ours.parquet and ours.csv with vessel-hydro's writeStudyParquet / writeStudyCsv (through
// Vite's SSR loader, so the TypeScript sources run as they are) from tools/study/fixtureTable.ts, for
// tools/study/read_table.py to read back with pandas, pyarrow, polars and DuckDB.
// Run from the repository root: node tools/study/write_tables.mjs
import { mkdirSync, writeFileSync } from 'node:fs';
import { createServer } from 'vite';

const dir = 'tests/fixtures/study';
const server = await createServer({ configFile: false, server: { middlewareMode: true }, appType: 'custom', logLevel: 'error', optimizeDeps: { noDiscovery: true, include: [] } });
try {
  const { writeStudyCsv, writeStudyParquet } = await server.ssrLoadModule('/src/simulation/study/table.ts');
  const { fixtureTable } = await server.ssrLoadModule('/tools/study/fixtureTable.ts');
  mkdirSync(dir, { recursive: true });
  writeFileSync(`${dir}/ours.parquet`, writeStudyParquet(fixtureTable()));
  writeFileSync(`${dir}/ours.csv`, writeStudyCsv(fixtureTable()));
} finally {
  await server.close();
}
