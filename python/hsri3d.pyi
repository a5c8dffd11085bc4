"""Type stubs of the Python module hsri3d (docs/python.md).

Units are the report's: inches, pounds, seconds, degrees, g for linear accelerations (the
printed pages' units); every channel names its unit (Result.units).
"""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy
import numpy.typing

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
Value = Union[float, int, bool, str, Sequence[Union[float, int, str]]]


class Error(Exception):
    """Bad input or a failed operation, as the hsri3d program reports it."""

    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    card: Optional[str]
    field: Optional[int]
    field_meaning: Optional[str]
    key: Optional[str]
    message: str
    diagnostics: List[Dict[str, Any]]

    def __init__(self, text: str, file: Optional[str] = ..., line: Optional[int] = ...,
                 column: Optional[int] = ..., card: Optional[str] = ...,
                 field: Optional[int] = ..., field_meaning: Optional[str] = ...,
                 key: Optional[str] = ..., message: Optional[str] = ...,
                 diagnostics: Sequence[Dict[str, Any]] = ...) -> None: ...


class Model:
    """One compiled data deck: constant, shared by every run made from it."""

    @property
    def title(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def deck_number(self) -> int: ...
    @property
    def scenario(self) -> str: ...
    @property
    def dt_max(self) -> float: ...
    @property
    def t_max(self) -> float: ...
    @property
    def dt_print(self) -> float: ...


class ScenarioNode:
    """A map or list of a Scenario's document, read and changed by the scenario's names."""

    @property
    def path(self) -> str: ...
    def keys(self) -> List[str]: ...
    def to_yaml(self) -> str: ...
    def __getattr__(self, name: str) -> Any: ...
    def __setattr__(self, name: str, value: Value) -> None: ...
    def __getitem__(self, key: Union[str, int]) -> Any: ...
    def __setitem__(self, key: Union[str, int], value: Value) -> None: ...
    def __contains__(self, key: str) -> bool: ...
    def __len__(self) -> int: ...


class Scenario:
    """A card deck or scenario file as read: its decks and its scenario document."""

    @property
    def source(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def changed(self) -> bool: ...
    @property
    def decks(self) -> List[Model]: ...
    @property
    def warnings(self) -> List[str]: ...
    def model(self, deck: int = 1) -> Model: ...
    def to_yaml(self) -> str: ...
    def to_deck(self) -> str: ...
    def get(self, path: str) -> Any: ...
    def set(self, path: str, value: Value) -> None: ...
    def keys(self) -> List[str]: ...
    def __len__(self) -> int: ...
    def __getattr__(self, name: str) -> Any: ...
    def __setattr__(self, name: str, value: Value) -> None: ...


class Result:
    """The results of a run: channels as NumPy arrays, pages, injury data, messages."""

    @property
    def completed(self) -> bool: ...
    @property
    def stop_time(self) -> float: ...
    @property
    def stop_reason(self) -> str: ...
    @property
    def time(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def channels(self) -> Dict[str, numpy.typing.NDArray[numpy.float64]]: ...
    @property
    def units(self) -> Dict[str, str]: ...
    @property
    def channel_info(self) -> List[Dict[str, Any]]: ...
    @property
    def pages(self) -> str: ...
    @property
    def injury(self) -> Dict[str, Any]: ...
    @property
    def messages(self) -> List[Dict[str, Any]]: ...
    @property
    def statistics(self) -> Dict[str, Any]: ...
    @property
    def model(self) -> Model: ...
    def to_pandas(self) -> Any:
        """A pandas DataFrame indexed by time (s); df.attrs["units"] gives the units."""
    def write(self, dir: PathLike, name: str = "", recording: int = -1) -> List[str]: ...
    def agreement(self, reference_dir: PathLike) -> Dict[str, Any]: ...


class State:
    """A run stopped at a time: continue_run(state, until) continues a copy of it."""

    @property
    def time(self) -> float: ...
    @property
    def ended(self) -> bool: ...
    @property
    def model(self) -> Model: ...
    def result(self) -> Result: ...


Runnable = Union[Model, Scenario, PathLike]


def read(path: PathLike, units: Mapping[int, str] = ...) -> Scenario:
    """Reads a card deck or a scenario file (told apart by the content)."""


def loads(text: str, kind: str = "auto", name: str = "<string>",
          units: Mapping[int, str] = ...) -> Scenario:
    """Reads a card deck or a scenario from a string; kind "auto", "deck" or "scenario"."""


def run(model: Runnable, *, deck: int = 1, literal_negative_force: bool = False,
        date: str = "") -> Result:
    """Runs a deck to T_max; releases the GIL while it runs."""


def simulate(model: Runnable, until: Optional[float] = None, *, deck: int = 1,
             literal_negative_force: bool = False, date: str = "") -> State:
    """Starts a run and integrates it until `until` (s) or T_max."""


def continue_run(state: State, until: Optional[float] = None) -> State:
    """Continues a copy of `state` until `until` (s) or T_max; `state` stays as it was."""
