"""Stride for Python: the whole-body controller, the rigid-body model and (``import stride.sim``) the
simulation host, for scripts that sweep gains, run batches and plot (docs/python.md).

    import stride
    c = stride.Controller("configs/hrp2_stand.xml")
    q, v = c.initial_state()
    cycle = c.step(q, v, 0.0)          # cycle.qdd, cycle.tau, cycle.wrench, cycle.status, cycle.timing

    m = stride.Model("robots/hrp2/hrp2.robot.xml")
    J = m.frame_jacobian(q, "r_hand")  # 6 x nv, rows [linear; angular]

Errors of the configuration files are stride.ConfigError (a stride.Error) carrying the file:line message.
"""

from stride._core import (  # noqa: F401  (the public names of the package)
    AbiMismatchError,
    ConfigError,
    ConstructionError,
    Controller,
    Cycle,
    Error,
    LevelSummary,
    LibraryLoadError,
    LibraryNotFoundError,
    Model,
    NotAPluginError,
    ParameterSpec,
    PluginError,
    TermSummary,
    UnknownTypeError,
    VariableSummary,
)

__all__ = [
    "AbiMismatchError", "ConfigError", "ConstructionError", "Controller", "Cycle", "Error", "LevelSummary",
    "LibraryLoadError", "LibraryNotFoundError", "Model", "NotAPluginError", "ParameterSpec", "PluginError",
    "TermSummary", "UnknownTypeError", "VariableSummary",
]
