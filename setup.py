"""Builds qpgait's optional compiled kernels (qpgait/kinematics/_kernels.c) and puts the task
stacks of the top-level ``tasks/`` folder into the package (``qpgait/data/tasks/`` in a wheel);
everything else is in pyproject.toml. Without a C compiler the build skips the kernels and qpgait
uses its NumPy path."""

from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_py import build_py

TASKS = Path(__file__).resolve().parent / "tasks"


class BuildPyWithTasks(build_py):
    """``build_py`` that also copies ``tasks/*.yaml`` to ``qpgait/data/tasks/`` of the build: the
    stacks a user reads and copies live once, at the top level; an editable install reads them
    there (``qpgait.ik.stack.TASKS_DIR``)."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return
        target = Path(self.build_lib) / "qpgait" / "data" / "tasks"
        self.mkpath(str(target))
        for src in sorted(TASKS.glob("*.yaml")):
            self.copy_file(str(src), str(target / src.name))


setup(
    cmdclass={"build_py": BuildPyWithTasks},
    ext_modules=[
        Extension(
            "qpgait.kinematics._kernels",
            sources=["qpgait/kinematics/_kernels.c"],
            optional=True,
        )
    ],
)
