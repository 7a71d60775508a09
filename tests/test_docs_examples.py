"""Every ```python block of README.md and docs/*.md runs (each in a fresh namespace, cwd = repo root)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_BLOCK = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.MULTILINE | re.DOTALL)


def _blocks() -> list[tuple[str, str]]:
    out = []
    for path in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        text = path.read_text(encoding="utf-8")
        for i, match in enumerate(_BLOCK.finditer(text)):
            line = text.count("\n", 0, match.start()) + 1
            out.append((f"{path.name}:{line}#{i}", match.group(1)))
    return out


BLOCKS = _blocks()


def test_docs_have_examples():
    assert any(name.startswith("guide.md") for name, _ in BLOCKS)


@pytest.mark.parametrize("name, code", BLOCKS, ids=[name for name, _ in BLOCKS])
def test_docs_example_runs(name, code, monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace: dict = {"__name__": f"docs_example_{name}"}
    exec(compile(code, name, "exec"), namespace)  # noqa: S102 - running our own documentation
