"""qpgait: walking gaits for biped and humanoid robots, with stance-rooted (F-Jacobian) IK as a QP.

Quick start::

    import qpgait
    robot = qpgait.load_robot("paper24")
    print(robot.summary())
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__", "load_robot", "Robot"]


def __getattr__(name: str):
    # Lazy imports keep ``import qpgait`` (and the pure-numerics ``qpgait.gait``) light.
    if name in ("load_robot", "Robot"):
        from qpgait import robot as _robot

        return getattr(_robot, name)
    raise AttributeError(f"module 'qpgait' has no attribute {name!r}")
