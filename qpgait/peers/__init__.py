"""Peer IK solvers behind qpgait's solver registry: placo and pink solving qpgait's targets.

``make_solver("placo", robot, stack)`` / ``make_solver("pink", ...)`` build them; they implement
:class:`qpgait.ik.WalkingIK`, so the knot loop, ``qpgait compare`` and ``qpgait bench`` drive them
like qpgait's own solvers. Each needs its package (``placo``; ``pin-pink`` from the bench extra).
:class:`~qpgait.peers.placo_walker.PlacoWalker` is placo's own walk pattern generator as an
online walker (the peer of ``qpgait bench --online``).
"""
