"""Typed exceptions raised by mslv.

The compiled core translates its C++ exceptions into these classes, keeping the C++ message
intact (``str(err)`` is the full ``FILE:LINE: KEY: MESSAGE`` text for configuration errors).
"""

from __future__ import annotations

from typing import Optional

__all__ = ["Error", "ConfigError", "SimulationError", "PlanWarning"]


class Error(Exception):
    """Base class of every error mslv raises."""


class ConfigError(Error, ValueError):
    """Invalid configuration: a mission file, a table, a value set in code.

    Attributes
    ----------
    file : str
        Mission (or table) file the error points into; ``""`` for a mission built in code.
    key : str
        Mission-file key path of the bad value, e.g. ``"vehicle.stage[2].isp_vac_s"``
        (``""`` if the error is not about one key, e.g. a TOML syntax error).
    line : int
        1-based line in ``file``; 0 when there is none.
    detail : str
        The message alone, without file, line and key.
    """

    def __init__(self, message: str, file: str = "", key: str = "", line: int = 0,
                 detail: Optional[str] = None) -> None:
        super().__init__(message)
        self.file = file
        self.key = key
        self.line = line
        self.detail = message if detail is None else detail


class SimulationError(Error, RuntimeError):
    """The numerical integration failed (an integrator failure, non-finite state, steering function raised).

    Expected endings of a flight (orbit, impact, time limit, ...) are a status, never this error.

    Attributes
    ----------
    time_s : float or None
        Mission time [s] where the failure happened, if known.
    """

    def __init__(self, message: str, time_s: Optional[float] = None) -> None:
        super().__init__(message)
        self.time_s = time_s


class PlanWarning(UserWarning):
    """A finished flight whose plan looks wrong (the summary's ``warnings``, docs/outputs.md): a
    stage never ignited, a plan ended short of orbit with propellant left, a jettison item never dropped, the
    angle of attack at its limit for long, an orbit ended inside the atmosphere.
    :func:`mslv.simulate` issues one per sentence."""
