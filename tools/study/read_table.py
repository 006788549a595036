"""Reads the study tables vessel-hydro wrote (tests/fixtures/study/ours.parquet and ours.csv, made by
tools/study/write_tables.mjs) with pandas, pyarrow, polars and DuckDB, the way docs/studies/table.md tells users to,
and writes what each saw to tests/fixtures/study/read-table.json (per reader and column: the dtype and the values,
floats as float.hex() so that the Node test compares bits, names as text), and what pandas' default CSV float
parser makes of the same file (it is not round-trip exact: docs/studies/table.md says to pass float_precision). It also writes pandas.parquet and
pandas.csv, the same table written by pandas (cell and seed as int64, go as bool, default NaN spelling), for the
Node test to read with readStudyTable. Run from the repository root after write_tables.mjs:
  python3 tools/study/read_table.py
"""
import json
import math

import duckdb
import pandas as pd
import polars as pl
import pyarrow
import pyarrow.parquet as pq

DIR = "tests/fixtures/study"


def plain(v):
    """A cell as JSON: floats as float.hex() (exact bits, nan and inf included), ints and bools as floats, text as is."""
    if isinstance(v, str):
        return v
    if v is None:
        return None
    if isinstance(v, bool):
        return float(v).hex()
    return float(v).hex()


def columns(names, dtypes, values):
    return {n: {"dtype": str(d), "values": [plain(x) for x in vs]} for n, d, vs in zip(names, dtypes, values)}


def read_pandas(path):
    # float_precision="round_trip": pandas' default CSV float parser can be 1 ulp off (0.30000000000000004).
    df = pd.read_parquet(path) if path.endswith(".parquet") else pd.read_csv(path, float_precision="round_trip")
    return columns(list(df.columns), list(df.dtypes), [df[c].tolist() for c in df.columns])


def read_polars(path):
    df = pl.read_parquet(path) if path.endswith(".parquet") else pl.read_csv(path)
    return columns(df.columns, df.dtypes, [df[c].to_list() for c in df.columns])


def read_duckdb(path):
    rel = duckdb.sql(f"SELECT * FROM '{path}'")
    rows = rel.fetchall()
    return columns(rel.columns, rel.types, [[r[i] for r in rows] for i in range(len(rel.columns))])


def worst_case(path):
    """The go / no-go table over Hs x Tp, every other axis at its worst case (min of go), as pandas, polars and DuckDB
    compute it with the snippets of docs/studies/table.md: {reader: [[hs, tp, go], ...]} sorted by hs, tp."""
    df = pd.read_parquet(path)
    by_pandas = df.groupby(["hs [m]", "tp [s]"])["go"].min().unstack()
    pandas_rows = [[hs, tp, by_pandas.loc[hs, tp]] for hs in by_pandas.index for tp in by_pandas.columns]
    by_polars = pl.read_parquet(path).group_by("hs [m]", "tp [s]").agg(pl.col("go").min()).sort("hs [m]", "tp [s]")
    polars_rows = by_polars.rows()
    duckdb_rows = duckdb.sql(f"""SELECT "hs [m]", "tp [s]", min(go) AS go FROM '{path}' GROUP BY ALL ORDER BY ALL""").fetchall()
    return {name: [[float(x) for x in row] for row in rows] for name, rows in (("pandas", pandas_rows), ("polars", polars_rows), ("duckdb", duckdb_rows))}


def other_spellings():
    """What polars and DuckDB make of JavaScript's own spellings (Infinity, -Infinity) and of lower-case nan: the
    column types they infer, for docs/studies/table.md's reason to write NaN, inf and -inf."""
    path = "/tmp/vessel-hydro-spellings.csv"
    with open(path, "w") as f:
        f.write("a,infinity,nan\n1,Infinity,nan\n2,-Infinity,nan\n")
    rel = duckdb.sql(f"SELECT * FROM read_csv('{path}')")
    return {"polars": {k: str(v) for k, v in pl.read_csv(path).schema.items()}, "duckdb": dict(zip(rel.columns, map(str, rel.types)))}


def main():
    out = {
        "versions": {"pandas": pd.__version__, "pyarrow": pyarrow.__version__, "polars": pl.__version__, "duckdb": duckdb.__version__},
        "files": {},
    }
    for name in ("ours.parquet", "ours.csv"):
        path = f"{DIR}/{name}"
        entry = {"pandas": read_pandas(path), "polars": read_polars(path), "duckdb": read_duckdb(path)}
        if name.endswith(".csv"):
            entry["pandas_default_precision"] = columns(*(lambda df: (list(df.columns), list(df.dtypes), [df[c].tolist() for c in df.columns]))(pd.read_csv(path)))
        if name.endswith(".parquet"):
            study = json.loads(pq.read_metadata(path).metadata[b"vessel-hydro.study"])
            entry["metadata"] = {"vessel-hydro.study": study, "vessel-hydro.columns": json.loads(pq.read_metadata(path).metadata[b"vessel-hydro.columns"])}
            entry["pyarrow_schema"] = [f"{f.name}: {f.type}{'' if f.nullable else ' not null'}" for f in pq.read_schema(path)]
        out["files"][name] = entry
    out["worst_case"] = worst_case(f"{DIR}/ours.parquet")
    out["other_spellings"] = other_spellings()
    with open(f"{DIR}/read-table.json", "w") as f:
        json.dump(out, f, indent=1, ensure_ascii=False)
        f.write("\n")

    # The same table written by pandas: what a user's own post-processing would hand back to the page.
    df = pd.read_parquet(f"{DIR}/ours.parquet")
    df["cell"] = df["cell"].astype("int64")
    df["seed"] = df["seed"].astype("int64")
    df["go"] = df["go"].astype(bool)
    df.to_parquet(f"{DIR}/pandas.parquet", index=False)
    df.to_csv(f"{DIR}/pandas.csv", index=False)
    assert not any(math.isnan(x) for x in df["seed"])


if __name__ == "__main__":
    main()
