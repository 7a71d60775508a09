"""The one YAML reader of qpgait's input files (scenarios, robot specs, task stacks), with bounds.

:func:`load_yaml_file` (and :func:`load_yaml_text`) parse with PyYAML's safe loader, and refuse:

* files over :data:`MAX_FILE_BYTES` (these files are a few kB; the bound keeps a mistaken or
  hostile file from exhausting memory),
* text that is not UTF-8 (the error names the byte offset),
* duplicate keys in a mapping (PyYAML keeps the last one silently; the error names the key and
  both lines, or the line and both columns for a mapping on one line),
* nesting deeper than :data:`MAX_DEPTH` (the deepest real file nests 5 levels; deeper input would
  exhaust the parser's recursion),
* documents whose aliases expand to more than :data:`MAX_NODES` nodes ("billion laughs": a few
  lines whose anchors refer to each other expand exponentially), and recursive aliases,
* integers of more than :data:`MAX_INT_DIGITS` digits, and more than one document.

Every refusal is one :class:`~qpgait.errors.InputError` line naming the file, the line (when
known), what was found and the bound with its reason.
"""

from __future__ import annotations

import stat as _stat
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from qpgait.errors import InputError

__all__ = [
    "MAX_DEPTH",
    "MAX_FILE_BYTES",
    "MAX_INT_DIGITS",
    "MAX_NODES",
    "load_yaml_file",
    "load_yaml_text",
    "read_text_file",
]

#: Largest input file [bytes]: 1 MiB (shipped scenarios, specs and stacks are under 5 kB).
MAX_FILE_BYTES = 1 << 20
#: Deepest nesting of mappings and sequences (real files nest at most 5 levels).
MAX_DEPTH = 32
#: Most nodes a document may hold once its aliases are expanded.
MAX_NODES = 200_000
#: Longest integer literal [digits] (converting longer ones is slow, and no field needs them).
MAX_INT_DIGITS = 30


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader with a depth bound while composing and duplicate-key / integer checks."""

    def __init__(self, stream: str, source: str):
        super().__init__(stream)
        self._source = source
        self._depth = 0

    # ----------------------------------------------------------------- composing
    def compose_node(self, parent, index):  # noqa: D102 - PyYAML's hook
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise InputError(
                    f"nesting deeper than {MAX_DEPTH} levels at line {mark.line + 1} (qpgait files nest "
                    "at most a few levels; the bound keeps the parser from exhausting its stack)",
                    source=self._source,
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    # ----------------------------------------------------------------- constructing
    def construct_mapping(self, node, deep=False):  # noqa: D102 - PyYAML's hook
        if isinstance(node, MappingNode):
            seen: dict[Any, tuple[int, int]] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    hash(key)
                except TypeError:
                    continue  # PyYAML reports unhashable keys itself
                mark = key_node.start_mark
                here = (mark.line + 1, mark.column + 1)
                if key in seen:
                    (line0, col0), (line, col) = seen[key], here
                    where = (f"line {line}, columns {col0} and {col}" if line0 == line
                             else f"lines {line0} and {line}")
                    raise InputError(
                        f"duplicate key {key!r} at {where} (each key may appear once in a mapping)",
                        source=self._source,
                    )
                seen[key] = here
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):  # noqa: D102 - PyYAML's hook
        digits = len(str(node.value).replace("_", "").lstrip("+-"))
        if digits > MAX_INT_DIGITS:
            raise InputError(
                f"integer of {digits} digits at line {node.start_mark.line + 1}; at most "
                f"{MAX_INT_DIGITS} digits are read (no field needs more)",
                source=self._source,
            )
        return super().construct_yaml_int(node)


_BoundedLoader.add_constructor("tag:yaml.org,2002:int", _BoundedLoader.construct_yaml_int)


def _expanded_size(root: Node, source: str) -> int:
    """Number of nodes of ``root`` with every alias expanded; raises past :data:`MAX_NODES`."""
    sizes: dict[int, int] = {}
    active: set[int] = set()

    def size(node: Node) -> int:
        key = id(node)
        if key in sizes:
            return sizes[key]
        if key in active:
            raise InputError(
                f"recursive alias at line {node.start_mark.line + 1} (an anchor used inside itself)",
                source=source,
            )
        if isinstance(node, ScalarNode):
            return 1
        active.add(key)
        total = 1
        children: list[Node] = []
        if isinstance(node, SequenceNode):
            children = list(node.value)
        elif isinstance(node, MappingNode):
            for k, v in node.value:
                children += [k, v]
        for child in children:
            total += size(child)
            if total > MAX_NODES:
                raise InputError(
                    f"the document expands to more than {MAX_NODES} nodes (aliases referring to "
                    f"aliases, near line {node.start_mark.line + 1}); the bound keeps a few lines from "
                    "expanding into gigabytes",
                    source=source,
                )
        active.discard(key)
        sizes[key] = total
        return total

    return size(root)


def _yaml_error(exc: yaml.YAMLError, source: str) -> InputError:
    if isinstance(exc, yaml.reader.ReaderError):
        return InputError(f"YAML syntax error: character {exc.character!r} at position {exc.position} is "
                          "not allowed in YAML text", source=source)
    mark = getattr(exc, "problem_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    problem = getattr(exc, "problem", None)
    detail = f": {problem}" if problem else ""
    return InputError(f"YAML syntax error{where}{detail}", source=source)


def load_yaml_text(text: str, source: str = "<yaml>") -> Any:
    """Parse one YAML document from ``text`` with the bounds of this module.

    Raises:
        InputError: a syntax error (with its line) or a bound exceeded (see the module docstring).
    """
    if len(text) > MAX_FILE_BYTES:
        raise InputError(
            f"{len(text)} characters; at most {MAX_FILE_BYTES} are read (qpgait's files are a few kB)",
            source=source,
        )
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise InputError(f"a NUL character at line {line}; a YAML file is text", source=source)
    loader = None
    try:
        loader = _BoundedLoader(text, source)  # (its reader rejects control characters)
        node = loader.get_single_node()
        if node is None:
            return None
        _expanded_size(node, source)
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise _yaml_error(exc, source) from None
    except RecursionError:
        raise InputError(
            f"nesting too deep to read (at most {MAX_DEPTH} levels)", source=source
        ) from None
    except (ValueError, OverflowError) as exc:  # a scalar PyYAML cannot convert (e.g. a bad date)
        if isinstance(exc, InputError):
            raise
        raise InputError(f"cannot read a value: {exc}", source=source) from None
    finally:
        if loader is not None:
            loader.dispose()


def read_text_file(
    path: str | Path, *, what: str = "file", source: str | None = None, max_bytes: int = MAX_FILE_BYTES
) -> str:
    """The UTF-8 text of a regular file of at most ``max_bytes`` bytes (a leading BOM dropped).

    A FIFO, a device or a directory is refused before it is opened (reading one could block
    forever or never end).

    Raises:
        InputError: missing or unreadable file, not a regular file, too large, not UTF-8.
    """
    path = Path(path)
    src = source or str(path)
    try:
        st = path.stat()
    except FileNotFoundError:
        raise InputError(f"{what} not found", source=src) from None
    except OSError as exc:
        raise InputError(f"cannot read the {what}: {exc.strerror or exc}", source=src) from None
    if _stat.S_ISDIR(st.st_mode):
        raise InputError(f"is a directory, not a {what}", source=src)
    if not _stat.S_ISREG(st.st_mode):
        raise InputError(f"not a regular file (a {what} must be one)", source=src)
    if st.st_size > max_bytes:
        raise InputError(
            f"{st.st_size} bytes; a {what} may have at most {max_bytes} bytes (qpgait's files are "
            "a few kB; the bound keeps a wrong file from exhausting memory)",
            source=src,
        )
    try:
        with open(path, "rb") as fh:
            data = fh.read(max_bytes + 1)
    except OSError as exc:
        raise InputError(f"cannot read the {what}: {exc.strerror or exc}", source=src) from None
    if len(data) > max_bytes:
        raise InputError(f"more than {max_bytes} bytes; a {what} may not be larger", source=src)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(
            f"not UTF-8 text: byte 0x{data[exc.start]:02x} at offset {exc.start} (line {line}); "
            "save the file as UTF-8",
            source=src,
        ) from None
    return text[1:] if text.startswith("\ufeff") else text


def load_yaml_file(path: str | Path, *, what: str = "file", source: str | None = None) -> Any:
    """Read and parse a YAML file with the bounds of this module.

    Args:
        path: the file.
        what: what the file is (``scenario file``, ``robot spec``, ...), for messages.
        source: name of the file in messages (default ``str(path)``).

    Raises:
        InputError: missing or unreadable file, not a regular file, too large, not UTF-8, or a
            YAML problem (see :func:`load_yaml_text`).
    """
    src = source or str(path)
    text = read_text_file(path, what=what, source=src)
    return load_yaml_text(text, src)

