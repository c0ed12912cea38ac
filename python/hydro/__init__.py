"""hydro: hydrostatics and motions of marine craft (Fossen, ch. 4), from Python.

A vessel is read once; each method is a command of the `hydro` CLI with its
options as keyword arguments, and returns a :class:`Report` whose
``to_dict()`` is what ``hydro COMMAND VESSEL --format json`` prints::

    import hydro
    tanker = hydro.Vessel.load("vessels/tanker.toml")
    print(tanker.periods().decoupled["heave"]["T_s"])

Warnings go to Python's :mod:`warnings` with the category
:class:`HydroWarning`; errors raise :class:`InputError` (a file, field or
line), :class:`OptionsError` (an option) or :class:`PhysicsError`, each
with the CLI's one-line message.
"""

from ._hydro import (
    HydroError,
    HydroWarning,
    InputError,
    OptionsError,
    PhysicsError,
    Report,
    Vessel,
    __version__,
)

__all__ = [
    "HydroError",
    "HydroWarning",
    "InputError",
    "OptionsError",
    "PhysicsError",
    "Report",
    "Vessel",
    "__version__",
]
