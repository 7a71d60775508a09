"""Command files for ``qpgait stream``, and the loop that plays them to a walker.

YAML::

    duration: 8.0                 # [s] optional; default: until at rest after the last event
    events:
      - {t: 0.0, start: true, vx: 0.1}
      - {t: 3.0, vx: 0.15, yaw_rate: 0.2}
      - {t: 6.0, stop: true}

CSV (header, one event per row; empty cells keep the previous value)::

    t,vx,vy,yaw_rate,event
    0.0,0.1,0,0,start
    3.0,0.15,0,0.2,
    6.0,,,,stop

Times in seconds from the start of the stream, speeds in m/s and rad/s (walking frame).
"""

from __future__ import annotations

import csv
import io
import math
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from qpgait.errors import InputError

__all__ = ["CommandEvent", "CommandScript", "load_commands", "parse_commands", "play"]

_KEYS = {"t", "vx", "vy", "yaw_rate", "start", "stop"}
_COLUMNS = ("t", "vx", "vy", "yaw_rate", "event")
MAX_DURATION_S = 600.0
#: most events of a command file: one every 6 ms over :data:`MAX_DURATION_S` (a walker ticks at
#: 5 to 10 ms; a file is also at most ``qpgait.yamlio.MAX_FILE_BYTES`` long)
MAX_EVENTS = 100_000


@dataclass(frozen=True)
class CommandEvent:
    """At time ``t`` [s]: optional new velocity ``(vx, vy, yaw_rate)``, then start/stop."""

    t: float
    velocity: tuple[float, float, float] | None = None
    start: bool = False
    stop: bool = False


@dataclass(frozen=True)
class CommandScript:
    """Events in time order and the stream's duration [s] (None: until at rest)."""

    events: tuple[CommandEvent, ...]
    duration: float | None = None


def _number(value, source: str, field: str, *, allow_none: bool = False) -> float | None:
    if value is None or value == "":
        if allow_none:
            return None
        raise InputError("missing; must be a number", source=source, field=field)
    if isinstance(value, bool):
        raise InputError(f"got {value!r}; must be a number", source=source, field=field)
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"got {value!r}; must be a number", source=source, field=field) from None
    if not math.isfinite(v):
        raise InputError(f"got {value!r}; must be finite", source=source, field=field)
    return v


def _flag(value, source: str, field: str) -> bool:
    if value is None or value == "":
        return False
    if isinstance(value, bool):
        return value
    raise InputError(f"got {value!r}; must be true or false", source=source, field=field)


def parse_commands(data, source: str = "<commands>") -> CommandScript:
    """A command script from parsed YAML (a mapping with ``events``, or a list of events).

    Raises:
        InputError: unknown keys, non-numbers, negative or decreasing times, start and stop in
            one event, a duration beyond 600 s.
    """
    duration = None
    if isinstance(data, dict):
        unknown = set(data) - {"events", "duration"}
        if unknown:
            raise InputError(f"unknown keys {sorted(unknown)}; allowed: events, duration", source=source)
        duration = _number(data.get("duration"), source, "duration", allow_none=True)
        if duration is not None and not 0 < duration <= MAX_DURATION_S:
            raise InputError(
                f"got {duration!r}; must be in (0, {MAX_DURATION_S}] s", source=source, field="duration"
            )
        data = data.get("events")
    if not isinstance(data, list) or not data:
        raise InputError("must have a non-empty list of events", source=source, field="events")
    if len(data) > MAX_EVENTS:
        raise InputError(
            f"{len(data)} events; at most {MAX_EVENTS} (one every 6 ms over {MAX_DURATION_S:g} s)",
            source=source, field="events",
        )
    events, last = [], (0.0, 0.0, 0.0)
    t_prev = 0.0
    for i, e in enumerate(data):
        f = f"events[{i}]"
        if not isinstance(e, dict):
            raise InputError(
                f"got {e!r}; must be a mapping (t, vx, vy, yaw_rate, start, stop)", source=source, field=f
            )
        unknown = set(e) - _KEYS
        if unknown:
            raise InputError(
                f"unknown keys {sorted(unknown)}; allowed: {', '.join(sorted(_KEYS))}", source=source, field=f
            )
        t = _number(e.get("t"), source, f"{f}.t")
        if t < t_prev or t > MAX_DURATION_S:
            raise InputError(
                f"got t = {t!r}; times must be in [0, {MAX_DURATION_S}] s and non-decreasing",
                source=source,
                field=f"{f}.t",
            )
        t_prev = t
        vel = [_number(e.get(k), source, f"{f}.{k}", allow_none=True) for k in ("vx", "vy", "yaw_rate")]
        velocity = None
        if any(v is not None for v in vel):
            velocity = tuple(last[j] if v is None else v for j, v in enumerate(vel))
            last = velocity
        start, stop = _flag(e.get("start"), source, f"{f}.start"), _flag(e.get("stop"), source, f"{f}.stop")
        if start and stop:
            raise InputError("start and stop in one event", source=source, field=f)
        events.append(CommandEvent(t, velocity, start, stop))
    return CommandScript(tuple(events), duration)


def _parse_csv(text: str, source: str) -> CommandScript:
    reader = csv.reader(io.StringIO(text))
    try:
        header = next(reader, None)
        cells = list(reader)
    except csv.Error as exc:  # a cell over the csv module's 128 KiB, a NUL byte, ...
        raise InputError(f"not a CSV table ({exc})", source=source, field=f"line {reader.line_num}") from None
    if not header or not cells:
        raise InputError("no rows; header t,vx,vy,yaw_rate,event and one event per row", source=source)
    header = [h.strip() for h in header]
    unknown = [h for h in header if h not in _COLUMNS]
    if unknown or "t" not in header or len(set(header)) != len(header):
        raise InputError(
            f"columns {', '.join(repr(h[:40]) for h in header)}; allowed: {', '.join(_COLUMNS)}, each once "
            "(t required)",
            source=source,
        )
    rows = []
    for i, row in enumerate(cells):
        if not any(c.strip() for c in row):
            continue  # a blank line
        if len(row) > len(header):  # (fewer are empty cells: the previous values)
            raise InputError(
                f"{len(row)} cells; the header has {len(header)} ({', '.join(header)})",
                source=source, field=f"row {i + 2}",
            )
        rows.append((i, dict(zip(header, row))))
    if len(rows) > MAX_EVENTS:
        raise InputError(f"{len(rows)} rows; at most {MAX_EVENTS} events", source=source)
    events = []
    for i, row in rows:
        ev = (row.get("event") or "").strip().lower()
        if ev not in ("", "start", "stop"):
            raise InputError(
                f"got {ev!r}; must be start, stop or empty", source=source, field=f"row {i + 2}.event"
            )
        e: dict = {"t": row.get("t")}
        for k in ("vx", "vy", "yaw_rate"):
            if (row.get(k) or "").strip():
                e[k] = row[k].strip()
        if ev:
            e[ev] = True
        events.append(e)
    return parse_commands(events, source)


def load_commands(path: str | Path) -> CommandScript:
    """Read a YAML (``.yaml``/``.yml``) or CSV (``.csv``) command file.

    Raises:
        InputError: missing, unreadable or malformed file (one line naming the file and field).
    """
    from qpgait.yamlio import load_yaml_file, read_text_file

    path = Path(path)
    if path.suffix.lower() == ".csv":  # a regular file of at most 1 MiB (not a FIFO: it could block)
        return _parse_csv(read_text_file(path, what="command file"), str(path))
    if path.suffix.lower() not in (".yaml", ".yml"):
        raise InputError("must be a .yaml, .yml or .csv command file", source=str(path))
    return parse_commands(load_yaml_file(path, what="command file"), str(path))


def apply_due_events(walker, events: deque, t_next: float) -> None:
    """Hand the walker every event of ``events`` (sorted, consumed from the left: a deque, so
    that a long script is played in linear time) due by ``t_next`` [s]: a velocity command, then
    start, then stop."""
    while events and events[0].t <= t_next + 1e-9:
        e = events.popleft()
        if e.velocity is not None:
            walker.command(*e.velocity)
        if e.start:
            walker.start()
        if e.stop:
            walker.stop()


def play(walker, script: CommandScript, *, settle: float = 0.5, on_tick=None) -> list:
    """Tick ``walker`` through ``script``; returns the :class:`~qpgait.online.TickOutput` s.

    Events are applied at the first tick at or after their time. Without a duration the stream
    ends ``settle`` seconds after the walk has come to rest (after its last event), or 60 s
    after the last event at most.

    Args:
        walker: a :class:`~qpgait.online.Walker` (fresh: its time is the stream's).
        script: the commands.
        settle: time kept after coming to rest [s].
        on_tick: called with each output (e.g. to record the walker's targets).
    """
    out = []
    events = deque(script.events)
    t_last = events[-1].t if events else 0.0
    end = script.duration
    rest_since = None
    while True:
        t_next = walker.t + walker.dt
        apply_due_events(walker, events, t_next)
        o = walker.tick()
        out.append(o)
        if on_tick is not None:
            on_tick(o)
        if end is not None:
            if o.t >= end - 1e-9:
                break
            continue
        if not events and not walker.walking:
            rest_since = o.t if rest_since is None else rest_since
            if o.t - rest_since >= settle - 1e-9:
                break
        else:
            rest_since = None
        if o.t > t_last + 60.0:
            break
    return out


def velocities(out: list) -> np.ndarray:
    """Joint velocities of the outputs [rad/s], shape (n, nq)."""
    return np.array([o.qd for o in out])
