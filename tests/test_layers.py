"""The layers hold for every import, those inside functions included: each module of qpgait
imports only its own layer and those below (docs/design.md, "Layers")."""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "qpgait"

#: lowest first; a module may import its own layer and those below it
LAYERS: tuple[frozenset[str], ...] = (
    frozenset(
        {"errors", "limits", "messages", "yamlio", "interrupts", "outdir", "display", "data"}
        | {"timing", "rundir"}
    ),
    frozenset({"gait"}),
    frozenset({"robot"}),
    frozenset({"kinematics"}),
    frozenset({"ik"}),
    frozenset({"peers"}),
    frozenset({"walk", "dynamics"}),
    frozenset({"scenario", "report", "viewer", "sim", "online", "sweep", "control"}),
    frozenset({"robustness"}),
    frozenset({"cli", "__main__", "__init__"}),
)
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}


def _part(module_path: Path) -> str:
    """The top-level part of qpgait a file belongs to (``ik`` for qpgait/ik/solver.py,
    ``errors`` for qpgait/errors.py)."""
    rel = module_path.relative_to(PACKAGE).parts
    return rel[0][: -len(".py")] if len(rel) == 1 else rel[0]


def _imports(source: str, package_parts: tuple[str, ...]):
    """``(line, imported qpgait part)`` of every import in ``source`` (module level, inside
    functions and classes, relative ones resolved against ``package_parts``)."""
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the module's own package upwards
                base = package_parts[: len(package_parts) - node.level + 1]
                names = [".".join((*base, node.module or ""))]
            else:
                names = [node.module or ""]
        else:
            continue
        for name in names:
            parts = name.split(".")
            if parts[0] == "qpgait" and len(parts) > 1 and parts[1]:
                yield node.lineno, parts[1]


def upward_imports(path: Path, source: str | None = None) -> list[str]:
    """The imports of the file at ``path`` that reach a higher layer (``file:line part -> part``)."""
    part = _part(path)
    text = path.read_text(encoding="utf-8") if source is None else source
    pkg = ("qpgait", *path.relative_to(PACKAGE).parts[:-1])
    out = []
    for line, target in _imports(text, pkg):
        if target not in RANK:
            out.append(f"{path.relative_to(PACKAGE.parent)}:{line} imports qpgait.{target}, in no layer")
        elif RANK[target] > RANK[part]:
            out.append(f"{path.relative_to(PACKAGE.parent)}:{line} {part} -> {target} (upward)")
    return out


def test_every_part_of_the_package_has_a_layer():
    parts = {_part(p) for p in PACKAGE.rglob("*.py")}
    assert parts <= set(RANK), sorted(parts - set(RANK))


def test_no_module_imports_a_higher_layer_even_inside_a_function():
    files = sorted(PACKAGE.rglob("*.py"))
    assert len(files) > 50
    found = [v for path in files for v in upward_imports(path)]
    assert found == []


@pytest.mark.parametrize(
    "planted",
    [
        "def f():\n    from qpgait.walk import walk\n    return walk\n",
        "class A:\n    def m(self):\n        import qpgait.scenario.build\n",
        "def f():\n    from ..peers import placo_ik\n",
    ],
)
def test_a_planted_upward_import_inside_a_function_is_found(planted):
    path = PACKAGE / "ik" / "solver.py"
    source = path.read_text(encoding="utf-8") + "\n\n" + textwrap.dedent(planted)
    found = upward_imports(path, source)
    assert len(found) == 1 and "ik -> " in found[0]
    assert upward_imports(path) == []  # the file as it is: clean


def test_the_core_imports_and_solves_without_the_peers():
    """placo and pink are the [peers] extra: with neither importable, the core loads, solves a
    walk with its own solver, and asking for a peer says which package and extra to install."""
    import subprocess
    import sys

    code = textwrap.dedent(
        """
        import sys
        sys.modules["placo"] = None  # (an import of placo now raises ImportError)
        sys.modules["pink"] = None
        import qpgait, qpgait.ik, qpgait.walk, qpgait.scenario
        from qpgait.errors import UnknownNameError
        from qpgait.ik import available_solvers, load_task_stack, make_solver
        assert "placo" not in available_solvers() and "qp" in available_solvers()
        robot = qpgait.load_robot("paper24")
        make_solver("qp", robot, load_task_stack("fjacobian"))
        try:
            make_solver("placo", robot, load_task_stack("fjacobian"))
        except UnknownNameError as exc:
            print(exc)
        """
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         cwd=PACKAGE.parent)  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    assert "needs the package placo" in out.stdout and "qpgait[peers]" in out.stdout


def _full_imports(path: Path) -> set[str]:
    """The full names of the qpgait modules ``path`` imports (``from qpgait.x import y``: both
    ``qpgait.x`` and ``qpgait.x.y``, a submodule or a name in it), function-level ones included."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names)
    return {n for n in out if n.startswith("qpgait.")}


def test_the_walker_is_a_library_object_and_run_directories_have_one_reader():
    """Beyond the layer order: the online walker imports nothing of the scenario layer (the
    factory ``qpgait.online.factory`` builds it from a scenario), and every reader of run
    directories (viewer, MuJoCo replay, robustness) uses ``qpgait.rundir``, not the viewer's
    old module (kept as an alias, imported by nothing in the package)."""
    walker = _full_imports(PACKAGE / "online" / "walker.py")
    assert not {n for n in walker if n.startswith("qpgait.scenario")}, walker
    users = sorted(
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if p != PACKAGE / "viewer" / "run.py" and "qpgait.viewer.run" in _full_imports(p)
    )
    assert users == []
    readers = {
        str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py") if "qpgait.rundir" in _full_imports(p)
    }
    assert {"viewer/core.py", "sim/replay.py"} <= readers
