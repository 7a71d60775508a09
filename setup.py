"""Builds qpgait's optional compiled kernels (qpgait/kinematics/_kernels.c); everything else is in
pyproject.toml. Without a C compiler the build skips them and qpgait uses its NumPy path."""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "qpgait.kinematics._kernels",
            sources=["qpgait/kinematics/_kernels.c"],
            optional=True,
        )
    ]
)
