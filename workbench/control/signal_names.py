"""Names of the signals where the architecture's controller meets the plant and the gains.

The wiring (:mod:`workbench.control.wiring`) builds one controller ``Cf`` whose ports are named
by what they connect to, ``<kind>:<name>``:

====== ==================== ===================================================================
prefix :class:`SignalKind`  the signal
====== ==================== ===================================================================
``y``  ``PLANT_OUTPUT``     a plant output read by the controller (``y:phi``); also the law's
                            sensor inputs (:meth:`Architecture.control_law`)
``ym`` ``MEASURED``         that output with the axes' output disturbances added (``ym:phi``)
``z``  ``GAIN_INPUT``       what one gain use multiplies, an output of ``Sigma`` (``z:roll/fb0/phi/P``)
``v``  ``GAIN_OUTPUT``      the gain use's product ``gamma z``, fed back into ``Sigma``
``u``  ``PLANT_INPUT``      the controller's drive of a plant input (``u:dlat``)
``strain`` ``STRAIN``       a strain output analysed for turbulence (``strain:strain_root_beam``)
====== ==================== ===================================================================

The ``z``/``v`` pairs are the LFT's open connections ``v = Gamma z``
(:mod:`workbench.control.closed_loop`); ``y``/``u`` are closed around the plant. Other signal
names of the wiring (``<axis>/stick``, ``<axis>/ucmd``, ...) carry no prefix.
"""
from __future__ import annotations

from enum import Enum


class SignalKind(Enum):
    """The prefix of a controller port's name: makes (:meth:`of`) and reads (:meth:`parse`) them.

    Examples
    --------
    >>> SignalKind.GAIN_INPUT.of("roll/beta")
    'z:roll/beta'
    >>> SignalKind.parse("y:phi")
    (<SignalKind.PLANT_OUTPUT: 'y'>, 'phi')
    >>> SignalKind.parse("roll/stick") is None
    True
    """

    PLANT_OUTPUT = "y"
    MEASURED = "ym"
    GAIN_INPUT = "z"
    GAIN_OUTPUT = "v"
    PLANT_INPUT = "u"
    STRAIN = "strain"

    def of(self, base: str) -> str:
        """The port name ``<prefix>:<base>`` (``base``: a plant signal or a gain-use label)."""
        return f"{self.value}:{base}"

    @classmethod
    def parse(cls, name: str) -> tuple["SignalKind", str] | None:
        """``(kind, base)`` of a port name, or None for a name without a known prefix."""
        prefix, sep, base = name.partition(":")
        if not sep:
            return None
        try:
            return cls(prefix), base
        except ValueError:
            return None


__all__ = ["SignalKind"]
