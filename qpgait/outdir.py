"""Output directories and files that are safe to write: checked first, locked, replaced atomically.

Every command that writes results (``run``, ``compare``, ``bench``, ``view``) goes through this
module:

* :func:`check_output_path` refuses, *before any work*, a path that exists and is not a directory,
  lies in a virtual system filesystem (``/proc``, ``/sys``, ``/dev``, ...), has a file where a
  parent directory should be, or whose nearest existing parent is not writable.
* :class:`OutputDir` creates the directory, takes its lock file (``.qpgait.lock``, holding the
  writer's pid; concurrent writers are refused, the lock of a process that died is taken over),
  removes a previous run's results before the new ones are written, and writes every file through
  :func:`atomic_path`: to a temporary name in the same directory, renamed into place with
  :func:`os.replace` once complete, so a reader never sees a half-written file.
* :class:`ResultSet` (``OutputDir.replacing``) replaces a command's result set *as a whole*: the
  new files are written into a staging directory inside the output directory; at the end the
  previous set's files are moved aside, the new ones moved in, and only then the old ones deleted.
  A command that fails or is stopped before that leaves the previous result as it was.
* Before any work, :class:`OutputDir` refuses a non-empty directory that is not a qpgait output
  (:func:`is_qpgait_output`), a file it would replace that is a directory (or not a regular file),
  and an input file that is one of the files it would replace.
* Lock, temporary and journal files are opened without following symbolic links
  (``O_NOFOLLOW``; temporary names also ``O_EXCL``): a planted link is refused, never written
  through.
* :func:`safe_component` turns free text (a scenario name) into one harmless path component.
* :func:`write_error` turns an :class:`OSError` of a write (a full disk, a read-only or failing
  filesystem) into one :class:`~qpgait.errors.InputError` line.

Errors are :class:`~qpgait.errors.InputError` naming the path and why (exit status 2 in the CLI).
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import logging
import os
import re
import secrets
import shutil
import socket
import stat
from collections.abc import Iterable, Iterator
from pathlib import Path

from qpgait.errors import InputError

log = logging.getLogger(__name__)

__all__ = [
    "LOCK_NAME",
    "OutputDir",
    "ResultSet",
    "atomic_path",
    "atomic_write_text",
    "check_output_file",
    "check_output_path",
    "default_run_dir",
    "is_qpgait_output",
    "is_temporary_name",
    "open_nofollow",
    "public_path",
    "safe_component",
    "write_error",
]

LOCK_NAME = ".qpgait.lock"
#: Roots of the kernel's virtual filesystems: nothing is ever written below them.
VIRTUAL_ROOTS = ("/proc", "/sys", "/dev")
#: Filesystem types of virtual (non-storage) mounts.
VIRTUAL_FS = frozenset(
    {
        "proc", "sysfs", "devtmpfs", "devpts", "cgroup", "cgroup2", "debugfs", "tracefs",
        "securityfs", "pstore", "bpf", "configfs", "fusectl", "mqueue", "hugetlbfs",
        "binfmt_misc", "efivarfs", "selinuxfs", "autofs", "rpc_pipefs", "nsfs",
    }
)
#: Longest path component made by :func:`safe_component` (file systems allow 255 bytes).
MAX_COMPONENT = 64
_TMP_RE = re.compile(r"^\..+\.tmp-\d+-[0-9a-f]{8}(\.[A-Za-z0-9]+)?$")
#: Staging (new set) and set-aside (previous set) directories of :class:`ResultSet`.
_SET_RE = re.compile(r"^\.qpgait-(new|old)-\d+-[0-9a-f]{8}$")
#: ``errno`` values of a write that failed for want of room or a usable filesystem.
WRITE_ERRNOS = frozenset(
    getattr(errno, n) for n in ("ENOSPC", "EDQUOT", "EFBIG", "EROFS", "EIO") if hasattr(errno, n)
)
_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)


# --------------------------------------------------------------------------- names
def safe_component(text: str, *, fallback: str = "scenario", max_len: int = MAX_COMPONENT) -> str:
    """``text`` as one path component that cannot leave its directory.

    Characters other than letters, digits, ``_``, ``.`` and ``-`` become ``_``; runs of dots
    collapse to one; leading dots, dashes and underscores are dropped (no hidden file, no ``..``,
    nothing that looks like an option); names longer than ``max_len`` are cut and end with a
    short hash of the full text (distinct names stay distinct). Empty results give ``fallback``.
    """
    raw = str(text)
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", raw)
    name = re.sub(r"\.{2,}", ".", name).lstrip("._-").rstrip(".")
    if not name:
        name = fallback
    if len(name) > max_len:
        digest = hashlib.sha1(raw.encode("utf-8", "surrogatepass")).hexdigest()[:8]
        name = f"{name[: max_len - 9].rstrip('._-')}-{digest}"
    return name


def default_run_dir(name: str, solver: str, jacobian: str) -> Path:
    """``runs/<name>-<solver>-<jacobian>`` (relative), each part made safe by :func:`safe_component`."""
    solver_part = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(solver))[:MAX_COMPONENT] or "solver"
    kind = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(jacobian))[:MAX_COMPONENT] or "jacobian"
    return Path("runs") / f"{safe_component(name)}-{solver_part}-{kind}"


def is_temporary_name(name: str) -> bool:
    """Whether ``name`` is a temporary file of :func:`atomic_path` (left by a killed writer)."""
    return bool(_TMP_RE.match(name))


def is_own_name(name: str) -> bool:
    """Whether ``name`` is qpgait's bookkeeping (the lock, a temporary file, a staging directory)."""
    return name == LOCK_NAME or is_temporary_name(name) or bool(_SET_RE.match(name))


def _names_qpgait(obj, depth: int = 3) -> bool:
    if isinstance(obj, dict):
        return "qpgait" in obj or (depth > 1 and any(_names_qpgait(v, depth - 1) for v in obj.values()))
    if isinstance(obj, list) and depth > 1:
        return any(_names_qpgait(v, depth - 1) for v in obj[:50])
    return False


def is_qpgait_output(path: str | Path) -> bool:
    """Whether the directory ``path`` may take qpgait's results: it is empty (but for qpgait's own
    lock and temporary names), or a ``*.json`` file at its top (a regular file up to 4 MB) is one
    of qpgait's: a JSON object naming qpgait's version (``versions.qpgait``, ``qpgait``,
    ``environment.packages.qpgait``), as every result set's index file does (``summary.json``,
    ``sim.json``, ``sweep.json``, ``latency.json``, ``comparison.json``, ``bench.json``...)."""
    try:
        entries = [e for e in os.scandir(path) if not is_own_name(e.name)]
    except OSError:
        return False
    if not entries:
        return True

    def size(e) -> int:
        try:
            return e.stat(follow_symlinks=False).st_size
        except OSError:
            return 0

    for e in sorted(entries, key=size):  # (index files are small: read first)
        if not e.name.endswith(".json"):
            continue
        try:
            if not e.is_file(follow_symlinks=False) or e.stat(follow_symlinks=False).st_size > 4_000_000:
                continue
            fd = os.open(e.path, os.O_RDONLY | _NOFOLLOW)
            with os.fdopen(fd, "rb") as fh:
                doc = json.loads(fh.read().decode("utf-8"))
        except (OSError, ValueError):
            continue
        if _names_qpgait(doc):
            return True
    return False


def public_path(path: str | Path) -> Path:
    """The path a user knows for ``path``: a temporary file's target, a staged file's final place."""
    p = Path(path)
    parts = [q for q in p.parts if not _SET_RE.match(q)]
    p = Path(*parts) if parts else p
    m = re.match(r"^\.(.+)\.tmp-\d+-[0-9a-f]{8}(\.[A-Za-z0-9]+)?$", p.name)
    return p.with_name(m.group(1) + (m.group(2) or "")) if m else p


def write_error(exc: OSError, *, where: str | Path | None = None,
                kept: str = "the previous results are kept") -> InputError:
    """One line for an :class:`OSError` of a write: the file (``exc.filename``, else ``where``) as
    the user knows it, the reason, what was kept."""
    name = exc.filename or where
    what = str(public_path(name)) if name else "an output file"
    return InputError(f"{what}: cannot write: {exc.strerror or exc}; {kept}")


def open_nofollow(path: str | Path, flags: int, mode: int = 0o644, *, what: str = "file") -> int:
    """``os.open`` that refuses a symbolic link at ``path`` (and anything but a regular file).

    Raises:
        InputError: ``path`` is a symbolic link, or not a regular file.
        OSError: any other failure of ``os.open``.
    """
    try:
        fd = os.open(path, flags | _NOFOLLOW, mode)
    except OSError as exc:
        if exc.errno == errno.ELOOP or (exc.errno == errno.EEXIST and os.path.islink(path)):
            raise InputError(f"{path}: the {what} is a symbolic link; qpgait never writes through one "
                             "(remove it)") from None
        if exc.errno == errno.EISDIR:
            raise InputError(f"{path}: the {what} is a directory, not a regular file (remove it)") from None
        raise
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        raise InputError(f"{path}: the {what} is not a regular file (remove it)")
    return fd


# --------------------------------------------------------------------------- checks
def _mounts() -> list[tuple[str, str]]:
    """(mount point, filesystem type) of this machine's mounts, longest mount point first."""
    try:
        text = Path("/proc/self/mounts").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return []
    out = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) >= 3:
            point = parts[1].replace("\\040", " ").replace("\\011", "\t").replace("\\134", "\\")
            out.append((point, parts[2]))
    return sorted(out, key=lambda m: len(m[0]), reverse=True)


def _virtual_fs(path: Path) -> str | None:
    """Why ``path`` (absolute, symlinks resolved) is on a virtual filesystem, or None."""
    text = str(path)
    for root in VIRTUAL_ROOTS:
        if text == root or text.startswith(root + "/"):
            return f"it is inside {root}, a virtual system filesystem"
    for point, fstype in _mounts():
        if text == point or text.startswith(point.rstrip("/") + "/"):
            if fstype in VIRTUAL_FS:
                return f"it is on a virtual {fstype} filesystem mounted at {point}"
            return None
    return None


def _nearest_existing(path: Path) -> Path:
    p = path
    while not os.path.lexists(p) and p != p.parent:
        p = p.parent
    return p


def _resolved(path: Path) -> Path:
    try:
        return Path(os.path.realpath(path))
    except (OSError, ValueError):
        return path


def check_output_path(path: str | Path, *, what: str = "output directory", label: str = "--out") -> Path:
    """Check that ``path`` can be (or already is) a writable directory, before any work is done.

    Args:
        path: the directory.
        what: what it is, for messages.
        label: the option or field it came from, for messages.

    Returns:
        The absolute path (symlinks kept).

    Raises:
        InputError: one line naming the path and why it cannot be used.
    """
    text = str(path)
    if not text or "\x00" in text:
        raise InputError(f"got {text!r}; must be a directory path without NUL characters", field=label)
    try:
        p = Path(os.path.abspath(os.path.expanduser(text)))
    except (OSError, ValueError) as exc:
        raise InputError(f"{text!r}: cannot be used as the {what} ({exc})", field=label) from None
    if len(os.fsencode(str(p))) > 4000 or any(len(os.fsencode(c)) > 255 for c in p.parts):
        raise InputError(f"{text[:80]!r}...: path too long for the {what}", field=label)
    why = _virtual_fs(_resolved(p))
    if why:
        raise InputError(f"{p}: cannot be the {what}: {why}", field=label)
    if os.path.lexists(p):
        if not p.is_dir():
            kind = "a broken symbolic link" if p.is_symlink() and not p.exists() else "a file"
            raise InputError(f"{p}: cannot be the {what}: it exists and is {kind}, not a directory",
                             field=label)
        if not os.access(p, os.W_OK | os.X_OK):
            raise InputError(f"{p}: cannot be the {what}: the directory is not writable", field=label)
        return p
    base = _nearest_existing(p.parent)
    if not base.is_dir():
        raise InputError(f"{p}: cannot be the {what}: {base} is a file, not a directory", field=label)
    if _virtual_fs(_resolved(base)):
        raise InputError(f"{p}: cannot be the {what}: {_virtual_fs(_resolved(base))}", field=label)
    if not os.access(base, os.W_OK | os.X_OK):
        raise InputError(
            f"{p}: cannot be the {what}: the parent directory {base} is not writable", field=label
        )
    return p


def check_output_file(path: str | Path, *, what: str = "output file", label: str = "-o") -> Path:
    """Check that ``path`` can be written as a file (its directory exists or can be created).

    Raises:
        InputError: the path is a directory, on a virtual filesystem, or its directory is unusable.
    """
    text = str(path)
    if not text or "\x00" in text:
        raise InputError(f"got {text!r}; must be a file path without NUL characters", field=label)
    p = Path(os.path.abspath(os.path.expanduser(text)))
    if p.is_dir():
        raise InputError(f"{p}: cannot be the {what}: it is a directory", field=label)
    if os.path.lexists(p) and not p.is_file():
        raise InputError(f"{p}: cannot be the {what}: it exists and is not a regular file", field=label)
    check_output_path(p.parent, what=f"directory of the {what}", label=label)
    return p


# --------------------------------------------------------------------------- atomic writes
def _temp_name(target: Path) -> Path:
    return target.with_name(f".{target.stem}.tmp-{os.getpid()}-{secrets.token_hex(4)}{target.suffix}")


@contextlib.contextmanager
def atomic_path(target: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success rename it onto ``target``.

    The temporary name keeps ``target``'s suffix (matplotlib picks the format from it); it is
    created empty first, exclusively and without following links. On any
    exception (including KeyboardInterrupt) the temporary file is removed and ``target`` is left
    as it was.
    """
    target = Path(target)
    tmp = _temp_name(target)
    os.close(open_nofollow(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, what="temporary file"))
    try:
        yield tmp
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def atomic_write_text(target: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``target`` through :func:`atomic_path`."""
    target = Path(target)
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return target


# --------------------------------------------------------------------------- lock
def _pid_alive(pid: int) -> bool:
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    except OSError:
        return False
    return True


def _looks_like_qpgait(pid: int) -> bool:
    """Whether process ``pid`` runs qpgait (True when it cannot be told)."""
    try:
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return True
    return b"qpgait" in cmdline


def _read_lock(path: Path, fd: int | None = None) -> tuple[int | None, str]:
    """(pid, host) of the lock file, read from ``fd`` (else opened without following links)."""
    try:
        own = fd is None
        if own:
            fd = os.open(path, os.O_RDONLY | _NOFOLLOW)
        try:
            text = os.pread(fd, 200, 0).decode("utf-8", errors="replace")
        finally:
            if own:
                os.close(fd)
    except OSError:
        return None, ""
    fields = text.split()
    pid = int(fields[0]) if fields and fields[0].isdigit() and len(fields[0]) < 10 else None
    host = fields[1] if len(fields) > 1 else ""
    return pid, host


class OutputDir:
    """A locked output directory (see the module docstring).

    Args:
        path: the directory (created with its parents if needed).
        what, label: for messages.

    Before anything is created, a non-empty directory that is not a qpgait output is refused
    (unless ``foreign_ok``: e.g. ``simulate`` writing into the run directory it reads), and so are
    the files of ``replaces`` (names) and ``patterns`` (globs) that are directories or not regular
    files, and ``inputs`` that are among them (:meth:`check_inputs`).

    Use as a context manager, or call :meth:`open` and :meth:`close`::

        with OutputDir("runs/x") as out:
            out.clear(["summary.json", "knots.csv"])
            out.write_text("summary.json", text)
    """

    def __init__(
        self,
        path: str | Path,
        *,
        what: str = "output directory",
        label: str = "--out",
        replaces: Iterable[str] = (),
        patterns: Iterable[str] = (),
        inputs: dict[str, str | Path | None] | None = None,
        foreign_ok: bool = False,
    ):
        self.path = check_output_path(path, what=what, label=label)
        self.what, self.label = what, label
        self.replaces, self.patterns = list(replaces), list(patterns)
        self.created: list[Path] = []
        self._fd: int | None = None
        self._fd_new = False
        self.lock_path = self.path / LOCK_NAME
        self.result_set: ResultSet | None = None
        if os.path.isdir(self.path):
            if not foreign_ok:
                self.check_foreign()
            self.check_replaceable()
        self.check_inputs(inputs or {})

    # ----------------------------------------------------------------- checks before any work
    def check_foreign(self) -> None:
        """Refuse a non-empty directory that is not a qpgait output (:func:`is_qpgait_output`)."""
        if not is_qpgait_output(self.path):
            raise InputError(
                f"{self.path}: not a qpgait output directory (it holds other files and no qpgait "
                "summary); qpgait replaces only its own results: choose a new or empty directory",
                field=self.label,
            )

    def check_replaceable(self) -> None:
        """Refuse when a file the command would replace is a directory or not a regular file (or
        a symbolic link)."""
        for rel in [*self.replaces, *(self._matches(pat) for pat in self.patterns)]:
            for name in [rel] if isinstance(rel, str) else rel:
                p = self.path / name
                for parent in reversed(p.relative_to(self.path).parents[:-1]):  # subdirectories
                    q = self.path / parent
                    if os.path.islink(q) or (os.path.lexists(q) and not q.is_dir()):
                        raise InputError(f"{q}: must be a directory of qpgait's (it is a link or a file); "
                                         "remove it or choose another directory", field=self.label)
                if not os.path.lexists(p):
                    continue
                mode = os.lstat(p).st_mode
                if stat.S_ISDIR(mode):
                    raise InputError(f"{p}: is a directory where qpgait writes a file; remove it or "
                                     "choose another directory", field=self.label)
                if not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
                    raise InputError(f"{p}: is not a regular file; remove it or choose another "
                                     "directory", field=self.label)

    def _matches(self, pattern: str) -> list[str]:
        try:
            return [str(p.relative_to(self.path)) for p in sorted(self.path.glob(pattern))]
        except OSError:
            return []

    def check_inputs(self, inputs: dict[str, str | Path | None]) -> None:
        """Refuse an input file that is one of the files this directory's result set replaces.

        Args:
            inputs: the command's input files, by the option or argument they came from.
        """
        targets = [self.path / n for n in self.replaces]
        for label, given in inputs.items():
            if given is None:
                continue
            src = Path(os.path.abspath(os.path.expanduser(str(given))))
            real = _resolved(src)
            for t in targets:
                same = real == _resolved(t)
                if not same:
                    with contextlib.suppress(OSError):
                        same = os.path.samefile(src, t)
                if same:
                    raise InputError(
                        f"{given}: is also the output file {t}, which this command replaces; "
                        "copy it elsewhere or choose another output directory",
                        field=label,
                    )

        # ----------------------------------------------------------------- life cycle
    def open(self) -> OutputDir:
        """Create the directory (and missing parents) and take its lock.

        Interrupted (or failing) half-way, it leaves nothing behind: no lock file of its own, no
        directory it created.
        """
        try:
            return self._open()
        except BaseException:
            self.close(keep=False)
            raise

    def _open(self) -> OutputDir:
        missing = []
        p = self.path
        while not os.path.lexists(p) and p != p.parent:
            missing.append(p)
            p = p.parent
        try:
            for d in reversed(missing):
                os.mkdir(d)
                self.created.append(d)
        except FileExistsError:
            if not self.path.is_dir():
                raise InputError(f"{self.path}: cannot be the {self.what}: it is not a directory",
                                 field=self.label) from None
        except OSError as exc:
            self._remove_created()
            raise InputError(f"{self.path}: cannot create the {self.what}: {exc.strerror or exc}",
                             field=self.label) from None
        self._lock()
        self._remove_stale_sets()
        return self

    def _remove_stale_sets(self) -> None:
        """Staging directories and temporary files left by a killed writer (the lock is ours:
        nobody else writes here)."""
        try:
            entries = list(os.scandir(self.path))
        except OSError:
            return
        for e in entries:
            if _SET_RE.match(e.name) and e.is_dir(follow_symlinks=False):
                log.info("%s: removing a staging directory left by a stopped writer", e.path)
                shutil.rmtree(e.path, ignore_errors=True)
            elif is_temporary_name(e.name) and not e.is_dir(follow_symlinks=False):
                with contextlib.suppress(OSError):
                    os.unlink(e.path)

    def close(self, *, keep: bool = True) -> None:
        """Abandon a result set not committed, release the lock; with ``keep=False`` also remove
        the directories this object created (only if they are empty)."""
        if self.result_set is not None:
            self.result_set.abort()
            self.result_set = None
        if self._fd is not None:
            with contextlib.suppress(OSError):
                if os.path.samestat(os.fstat(self._fd), os.lstat(self.lock_path)):
                    os.unlink(self.lock_path)
            with contextlib.suppress(OSError):
                os.close(self._fd)
            self._fd = None
        if not keep:
            self._remove_created()

    def __enter__(self) -> OutputDir:
        return self.open()

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close(keep=exc_type is None or self.has_files())

    def _remove_created(self) -> None:
        for d in reversed(self.created):
            with contextlib.suppress(OSError):
                os.rmdir(d)  # only succeeds on an empty directory
        self.created = []

    def has_files(self) -> bool:
        """Whether the directory holds anything besides qpgait's lock and temporary names."""
        try:
            return any(not is_own_name(e.name) for e in os.scandir(self.path))
        except OSError:
            return False

    # ----------------------------------------------------------------- locking
    def _lock(self) -> None:
        try:
            import fcntl
        except ImportError:  # pragma: no cover - not POSIX
            fcntl = None
        for _ in range(5):
            try:
                fd = open_nofollow(self.lock_path, os.O_RDWR | os.O_CREAT | os.O_EXCL, what="lock file")
                self._fd_new = True  # created here: removed by close() if the lock is not taken
            except FileExistsError:
                fd = None
            except InputError as exc:
                raise InputError(str(exc), field=self.label) from None
            except OSError as exc:
                raise InputError(
                    f"{self.path}: cannot write into the {self.what}: {exc.strerror or exc}",
                    field=self.label,
                ) from None
            try:
                if fd is None:
                    fd = open_nofollow(self.lock_path, os.O_RDWR | os.O_CREAT, what="lock file")
                if fcntl is not None:
                    try:
                        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    except OSError as exc:
                        if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                            raise
                        self._refuse(_read_lock(self.lock_path, fd)[0])
                    if not os.path.samestat(os.fstat(fd), os.lstat(self.lock_path)):
                        os.close(fd)  # the holder removed it meanwhile: try the new file
                        continue
                pid, host = _read_lock(self.lock_path, fd)
                same_host = not host or host == socket.gethostname()
                if (pid is not None and pid != os.getpid() and same_host and _pid_alive(pid)
                        and _looks_like_qpgait(pid)):
                    self._refuse(pid)
                if pid is not None:
                    log.info("%s: taking over the stale lock of pid %d", self.lock_path, pid)
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()} {socket.gethostname()}\n".encode())
            except InputError:  # refused: the lock file is the holder's now (or not a file to use)
                if fd is not None:
                    os.close(fd)
                self._fd_new = False
                raise
            except BaseException:
                if fd is not None:
                    os.close(fd)
                if self._fd_new:  # a lock file this call made, not taken: not left behind
                    with contextlib.suppress(OSError):
                        os.unlink(self.lock_path)
                self._fd_new = False
                raise
            self._fd = fd
            self._fd_new = False
            return
        raise InputError(f"{self.lock_path}: could not take the lock (it keeps changing)", field=self.label)

    def _refuse(self, pid: int | None) -> None:
        who = f"pid {pid}" if pid is not None else "another process"
        raise InputError(
            f"{self.lock_path}: another qpgait process ({who}) is writing into {self.path}; "
            "wait for it to finish or choose another directory"
        )

    # ----------------------------------------------------------------- files
    @property
    def work(self) -> Path:
        """Where files are written now: the staging directory of the open result set, else the
        directory itself."""
        return self.result_set.work if self.result_set is not None else self.path

    def file(self, name: str) -> Path:
        """Path of ``name`` where it is written now (see :attr:`work`)."""
        return self.work / name

    def replacing(self, names: Iterable[str] | None = None, patterns: Iterable[str] | None = None,
                  *, first: str = "summary.json") -> ResultSet:
        """Open a :class:`ResultSet` replacing ``names`` (default: the ``replaces`` given to the
        constructor) and ``patterns``: until it is committed, :meth:`file`, :meth:`write_text` and
        :attr:`work` point into its staging directory."""
        rs = ResultSet(self.path, self.replaces if names is None else names,
                       self.patterns if patterns is None else patterns, first=first, owner=self)
        rs.open()
        self.result_set = rs
        return rs

    def clear(self, names: Iterable[str] = (), patterns: Iterable[str] = ()) -> list[str]:
        """Remove ``names``, files matching the glob ``patterns`` and stale temporary files.

        ``summary.json`` (if named) goes first, so a directory is never left with an old summary
        beside new files. Other files are left alone.
        """
        names = list(names)
        order = sorted(names, key=lambda n: n != "summary.json")
        removed = []
        for name in order:
            if self._unlink(self.path / name):
                removed.append(name)
        for pattern in patterns:
            for p in sorted(self.path.glob(pattern)):
                if p.is_file() and self._unlink(p):
                    removed.append(p.name)
        try:
            for entry in os.scandir(self.path):
                if is_temporary_name(entry.name) and entry.is_file() and self._unlink(Path(entry.path)):
                    removed.append(entry.name)
        except OSError:
            pass
        if removed:
            log.info("%s: removed the previous results (%s)", self.path, ", ".join(removed))
        return removed

    @staticmethod
    def _unlink(p: Path) -> bool:
        try:
            if p.is_dir() and not p.is_symlink():
                return False
            os.unlink(p)
        except FileNotFoundError:
            return False
        return True

    def write_text(self, name: str, text: str) -> Path:
        """Write ``name`` atomically (UTF-8), where files are written now (see :attr:`work`)."""
        return atomic_write_text(self.work / name, text)


# --------------------------------------------------------------------------- result sets
class ResultSet:
    """A command's result set, replacing the previous one in ``directory`` as a whole.

    The new files are written into :attr:`work`, a staging directory inside ``directory``
    (``.qpgait-new-<pid>-<hex>``, made by this object: no link can be planted in it). :meth:`commit`
    moves the previous set's files (``names`` and the files matching ``patterns``, ``first``
    before the others) into a set-aside directory, moves the new files in (``first`` last), and
    only then deletes the set-aside files; if a move fails, the moves done are undone. :meth:`abort`
    (any exception or interrupt before the commit) deletes the staging directory: the previous set
    stays as it was. A write error (:data:`WRITE_ERRNOS`: a full disk...) becomes one
    :class:`~qpgait.errors.InputError` line.

    Use as a context manager (commit on success, abort on an exception)::

        with ResultSet(d, ["sim.json", "sim.csv", "sim.png"], first="sim.json") as rs:
            (rs.work / "sim.json").write_text(...)
    """

    def __init__(self, directory: str | Path, names: Iterable[str], patterns: Iterable[str] = (), *,
                 first: str = "summary.json", owner: OutputDir | None = None):
        self.dir = Path(directory)
        self.names, self.patterns, self.first = list(names), list(patterns), first
        self.owner = owner
        self.work = self.dir
        self._open = False
        #: set once what is staged is a consistent (partial) set, its index file written: an
        #: interrupt (KeyboardInterrupt) leaving the ``with`` block then commits it before it
        #: propagates (partial results are kept); anything else still abandons the set
        self.complete = False

    def open(self) -> Path:
        """Create the staging directory; returns it."""
        self.work = self.dir / f".qpgait-new-{os.getpid()}-{secrets.token_hex(4)}"
        try:
            os.mkdir(self.work, 0o700)
        except OSError as exc:
            if exc.errno not in WRITE_ERRNOS:
                raise
            raise write_error(exc, where=self.dir, kept=self._kept()) from None
        self._open = True
        return self.work

    def __enter__(self) -> ResultSet:
        if not self._open:
            self.open()
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None or (self.complete and isinstance(exc, KeyboardInterrupt)):
            self.commit()
            return
        self.abort()
        if isinstance(exc, OSError) and exc.errno in WRITE_ERRNOS:
            raise write_error(exc, where=self.dir, kept=self._kept()) from None

    def _kept(self) -> str:
        return "nothing was replaced: the previous results are as they were"

    def _staged(self) -> list[Path]:
        out = []
        for root, dirs, files in os.walk(self.work):
            dirs.sort()
            out += [Path(root, f).relative_to(self.work) for f in sorted(files)]
        return out

    def _previous(self) -> list[Path]:
        rels = {Path(n) for n in self.names if os.path.lexists(self.dir / n)}
        for pat in self.patterns:
            rels |= {p.relative_to(self.dir) for p in self.dir.glob(pat)
                     if p.is_symlink() or p.is_file()}
        return [r for r in rels if not (self.dir / r).is_dir() or (self.dir / r).is_symlink()]

    def _order(self, rels: list[Path], *, first: bool) -> list[Path]:
        return sorted(rels, key=lambda r: ((str(r) == self.first) != first, str(r)))

    def commit(self) -> list[str]:
        """Swap the new set in (see the class docstring); returns the names moved in."""
        if not self._open:
            return []
        new = self._staged()
        old = self._previous()
        aside = self.dir / f".qpgait-old-{os.getpid()}-{secrets.token_hex(4)}"
        moved_old: list[Path] = []
        moved_new: list[Path] = []
        try:
            for rel in self._order(old, first=True):
                (aside / rel).parent.mkdir(parents=True, exist_ok=True, mode=0o700)
                os.rename(self.dir / rel, aside / rel)
                moved_old.append(rel)
            for rel in self._order(new, first=False):
                parent = (self.dir / rel).parent
                if os.path.islink(parent):
                    raise InputError(f"{parent}: is a symbolic link; qpgait never writes through one")
                parent.mkdir(parents=True, exist_ok=True)
                os.rename(self.work / rel, self.dir / rel)
                moved_new.append(rel)
        except BaseException as exc:
            undone = True
            for rel in reversed(moved_new):
                try:
                    os.rename(self.dir / rel, self.work / rel)
                except OSError:
                    undone = False
            for rel in reversed(moved_old):
                try:
                    os.rename(aside / rel, self.dir / rel)
                except OSError:
                    undone = False
            if undone:
                shutil.rmtree(aside, ignore_errors=True)
            else:
                log.error("%s: could not put the previous results back; they are in %s", self.dir, aside)
            self.abort()
            if isinstance(exc, OSError) and exc.errno in WRITE_ERRNOS:
                raise write_error(exc, where=self.dir, kept=self._kept()) from None
            raise
        shutil.rmtree(aside, ignore_errors=True)
        self.abort()  # (the staging directory, now empty)
        if old:
            log.info("%s: replaced the previous results (%s)", self.dir, ", ".join(map(str, old)))
        return [str(r) for r in new]

    def abort(self) -> None:
        """Delete the staging directory and what is in it (the previous set is untouched)."""
        if self._open:
            shutil.rmtree(self.work, ignore_errors=True)
            self._open = False
        self.work = self.dir
        if self.owner is not None and self.owner.result_set is self:
            self.owner.result_set = None
