"""Type stubs of hydro's compiled module (python/src/lib.rs)."""

import os
from typing import Any, Literal, Optional, Union, final

__version__: str

class HydroError(Exception):
    """Any error of hydro."""

class InputError(HydroError):
    """A file, a field or a line that cannot be read (the CLI's exit status 2)."""

    file: str
    field: Optional[str]
    line: Optional[int]

class PhysicsError(HydroError):
    """Data that cannot give a physical answer."""

class OptionsError(HydroError):
    """An option out of its range, or one that does not fit the vessel."""

class HydroWarning(UserWarning):
    """A warning hydro gives about its input or its answer."""

@final
class Report:
    """A command's result: ``to_dict()`` is the CLI's ``--format json``."""

    @property
    def notes(self) -> list[str]:
        """The CLI's ``hydro: note:`` lines."""
    @property
    def check_failed(self) -> bool:
        """A requested check failed (the CLI's exit status 1)."""
    def to_dict(self) -> dict[str, Any]:
        """The result as the CLI's ``--format json`` prints it."""
    def to_json(self) -> str:
        """The same as JSON text."""
    def __getattr__(self, name: str) -> Any:
        """A key of the result, as ``to_dict()[name]``."""

@final
class Vessel:
    """A vessel read once; every method computes from it."""

    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> "Vessel":
        """A vessel file (.toml or .json) and the data files it names."""
    @staticmethod
    def from_text(text: str, path: Union[str, os.PathLike[str]] = "vessel.toml") -> "Vessel":
        """A vessel file's text; the files it names are found from ``path``'s folder."""
    @property
    def name(self) -> str:
        """The vessel's name."""
    def gm(self, *, gmt_min: float = 0.15, gml_min: Optional[float] = None) -> Report:
        """``hydro gm``: GM_T and GM_L with their corrections against the criteria."""
    def restoring(
        self,
        *,
        about: Union[Literal["co", "cf"], tuple[float, float, float], None] = None,
        z: Optional[float] = None,
        phi: Optional[float] = None,
        theta: Optional[float] = None,
    ) -> Report:
        """``hydro restoring``: G about a point and g(η) at an attitude (degrees)."""
    def periods(
        self,
        *,
        about: Optional[Literal["cf", "cg", "co"]] = None,
        start: float = 0.5,
        draft: Optional[float] = None,
    ) -> Report:
        """``hydro periods``: decoupled and coupled natural periods."""
