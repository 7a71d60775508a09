"""The results table of a sweep: one row per point, written as it comes (CSV) and as Parquet.

``results.csv`` is the journal: its header is written once, and every finished point is appended
as one line and flushed (``os.fsync``) at once, so a sweep stopped in any way — Ctrl-C, a killed
driver, a lost machine — keeps every point that finished. ``results.parquet`` (pyarrow) holds the
same rows with their types; it is rewritten from all rows (to a temporary name, renamed into
place) every few seconds while the sweep runs and once at its end, so it is always a complete
Parquet file, at most a few seconds behind the CSV.

The journal is opened without following symbolic links (a ``results.csv`` that is a link, or not a
regular file, is refused: exit 2): it is never appended to, or cut, through a planted link.

``--resume`` reads the CSV back (typed by the columns' known types; a last line cut by a crash is
dropped), and the points whose ``point_id`` has a row are not run again. A point run again
(``--retry-failed``) appends a new row; the table keeps the last row of each point.

Columns: ``index``, ``point_id``, ``status`` (``ok``, ``error``, ``timeout``, ``worker_died``),
``error``, ``feasible``, the axes (dotted names, as in the sweep file), the metrics, ``elapsed_s``
(the point's time on its worker [s]), ``worker`` (``host:pid``), ``finished`` (UTC, ISO 8601).
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import logging
import math
import os
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from qpgait.errors import InputError

log = logging.getLogger(__name__)

__all__ = ["CSV_NAME", "PARQUET_NAME", "Column", "ResultsStore", "columns_for", "require_pyarrow"]

CSV_NAME = "results.csv"
PARQUET_NAME = "results.parquet"
PYARROW_HINT = 'pip install "qpgait[sweep]"'


@dataclass(frozen=True)
class Column:
    """A column of the table: ``name`` and ``dtype`` (``int``, ``float``, ``bool``, ``str``)."""

    name: str
    dtype: str


def require_pyarrow():
    """Import and return ``pyarrow`` (with ``pyarrow.parquet`` loaded).

    Raises:
        InputError: pyarrow is not installed (the message names the extra).
    """
    try:
        import pyarrow
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        raise InputError(
            f"qpgait sweep writes Parquet with pyarrow, which is not installed: {PYARROW_HINT} "
            "(or pip install pyarrow)"
        ) from None
    return pyarrow


def columns_for(param_types: dict[str, str], metrics: list[str]) -> list[Column]:
    """The table's columns for these axes (name -> type) and metrics."""
    from qpgait.sweep.metrics import METRICS

    cols = [
        Column("index", "int"),
        Column("point_id", "str"),
        Column("status", "str"),
        Column("error", "str"),
        Column("feasible", "bool"),
    ]
    cols += [Column(a, t) for a, t in param_types.items()]
    cols += [Column(m, METRICS[m].dtype) for m in metrics]
    cols += [Column("elapsed_s", "float"), Column("worker", "str"), Column("finished", "str")]
    return cols


def _cell(value: Any, dtype: str) -> str:
    if value is None:
        return ""
    if dtype == "bool":
        return "true" if value else "false"
    if dtype == "float":
        f = float(value)
        return repr(f) if math.isfinite(f) else ""
    if dtype == "int":
        return str(int(value))
    if not isinstance(value, str):
        return json.dumps(value, sort_keys=True)
    return value


def _parse(text: str, dtype: str) -> Any:
    if text == "":
        return None
    if dtype == "bool":
        return text == "true"
    if dtype == "float":
        return float(text)
    if dtype == "int":
        return int(text)
    return text


class ResultsStore:
    """The table of a sweep in its output directory (see the module docstring).

    Args:
        out_dir: the sweep's output directory (already created and locked).
        columns: from :func:`columns_for`.
        resume: keep the rows of ``results.csv`` (its header must be these columns); else the
            table starts empty (a previous table is replaced).
        parquet_every_s: rewrite ``results.parquet`` at most this often while rows come in [s].
    """

    def __init__(self, out_dir: Path, columns: list[Column], *, resume: bool, parquet_every_s: float = 5.0):
        self.dir = Path(out_dir)
        self.columns = columns
        self.names = [c.name for c in columns]
        self.types = {c.name: c.dtype for c in columns}
        self.csv_path = self.dir / CSV_NAME
        self.parquet_path = self.dir / PARQUET_NAME
        self.parquet_every_s = parquet_every_s
        self.rows: dict[str, dict[str, Any]] = {}
        self._dirty = False
        self._last_parquet = 0.0
        if resume and os.path.lexists(self.csv_path):
            self._read()
        else:
            self._start()
        fd = self._open(os.O_WRONLY | os.O_APPEND)
        self._fh = os.fdopen(fd, "a", encoding="utf-8", newline="")

    def _open(self, flags: int) -> int:
        """The journal's descriptor, opened without following a link (refused: InputError)."""
        from qpgait.outdir import open_nofollow

        return open_nofollow(self.csv_path, flags, what="results table (the sweep's journal)")

    # ----------------------------------------------------------------- reading
    def _start(self) -> None:
        from qpgait.outdir import atomic_write_text

        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.parquet_path)
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow(self.names)
        atomic_write_text(self.csv_path, buf.getvalue())  # (a link there is replaced, not followed)

    def _read(self) -> None:
        fd = self._open(os.O_RDWR)
        with os.fdopen(fd, "r+b") as fh:
            raw = fh.read()
            cut = raw.rfind(b"\n") + 1
            if cut < len(raw):  # a last line cut by a crash: dropped (that point runs again)
                log.warning("%s: dropping an incomplete last line (%d bytes)", self.csv_path, len(raw) - cut)
                fh.truncate(cut)
                raw = raw[:cut]
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise InputError(
                "not UTF-8; not a results table of qpgait sweep", source=str(self.csv_path)
            ) from None
        try:
            self._read_rows(csv.reader(io.StringIO(text)))
        except csv.Error as exc:  # a cell over the csv module's 128 KiB, a NUL byte, ...
            raise InputError(f"not a CSV table ({exc})", source=str(self.csv_path)) from None

    def _read_rows(self, reader) -> None:
        header = next(reader, None)
        if header is None:
            self._start()
            return
        if header != self.names:
            missing = [n for n in self.names if n not in header]
            extra = [n for n in header if n not in self.names]
            raise InputError(
                "its columns are not this sweep's ("
                + "; ".join(
                    p
                    for p in (
                        f"missing: {', '.join(missing)}" if missing else "",
                        f"not in this sweep: {', '.join(extra)}" if extra else "",
                        "in another order" if not missing and not extra else "",
                    )
                    if p
                )
                + "); --resume completes the same sweep: use another --out, or --overwrite",
                source=str(self.csv_path),
            )
        for line_no, cells in enumerate(reader, start=2):
            if len(cells) != len(self.names):
                raise InputError(
                    f"line {line_no} has {len(cells)} cells, the header {len(self.names)}",
                    source=str(self.csv_path),
                )
            try:
                row = {n: _parse(c, self.types[n]) for n, c in zip(self.names, cells)}
            except ValueError as exc:
                raise InputError(f"line {line_no}: {exc}", source=str(self.csv_path)) from None
            self.rows[str(row["point_id"])] = row
        self._dirty = True

    # ----------------------------------------------------------------- writing
    def add(self, row: dict[str, Any]) -> dict[str, Any]:
        """Append one point's row (the columns it lacks are empty); returns the stored row."""
        full = {n: row.get(n) for n in self.names}
        if full.get("finished") is None:
            full["finished"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow(
            [
                _cell(full[n], self.types[n]) if n != "error" else " ".join(str(full[n] or "").split())
                for n in self.names
            ]
        )
        self._fh.write(buf.getvalue())
        self._fh.flush()
        with contextlib.suppress(OSError):
            os.fsync(self._fh.fileno())
        self.rows[str(full["point_id"])] = full
        self._dirty = True
        return full

    def table_rows(self) -> list[dict[str, Any]]:
        """Every point's last row, by index."""
        return sorted(self.rows.values(), key=lambda r: int(r["index"]))

    def write_parquet(self, *, now: float | None = None, force: bool = False) -> bool:
        """Rewrite ``results.parquet`` if rows came in since the last write and ``parquet_every_s``
        has passed (or ``force``); returns whether it was written."""
        import time

        now = time.monotonic() if now is None else now
        if not self._dirty or (not force and now - self._last_parquet < self.parquet_every_s):
            return False
        write_parquet(self.parquet_path, self.table_rows(), self.columns)
        self._last_parquet = now
        self._dirty = False
        return True

    def close(self, *, write: bool = True) -> None:
        """Close the CSV (again: nothing); with ``write``, first write the Parquet file if behind."""
        try:
            if write and not self._fh.closed:
                self.write_parquet(force=True)
        finally:
            with contextlib.suppress(OSError):
                self._fh.close()


_ARROW = {"int": "int64", "float": "float64", "bool": "bool_", "str": "string"}


def write_parquet(path: Path, rows: list[dict[str, Any]], columns: list[Column]) -> None:
    """Write ``rows`` as a Parquet file with these columns' types, atomically."""
    pa = require_pyarrow()
    import pyarrow.parquet as pq

    from qpgait.outdir import atomic_path

    fields = [pa.field(c.name, getattr(pa, _ARROW[c.dtype])()) for c in columns]
    data = {}
    for c in columns:
        vals = [r.get(c.name) for r in rows]
        if c.dtype == "str":
            vals = [v if v is None or isinstance(v, str) else json.dumps(v, sort_keys=True) for v in vals]
        elif c.dtype == "float":
            vals = [
                None if v is None or (isinstance(v, float) and not math.isfinite(v)) else float(v)
                for v in vals
            ]
        data[c.name] = vals
    table = pa.table(data, schema=pa.schema(fields))
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)
