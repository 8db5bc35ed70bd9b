"""Blocks of the model-following control architecture (Fig. 6.1 of the dissertation).

Every block is an immutable dataclass that gives its state-space realisation with named signals
(:meth:`model`, a :class:`~workbench.lti.LinearModel`) and its frequency response
(:meth:`freqresp`). The architecture (``workbench.control.architecture``) wires the models by
name; the frequency responses are what a user (or a test) checks a block against.

Signal names are hierarchical with ``/`` (``roll/cm/d0``): python-control refuses ``.`` in
signal names, and every model here must convert with :meth:`LinearModel.to_control`.

Units follow the LCTR2 model files: ft, s, rad, inches of stick. Frequencies in rad/s unless the
name says ``_hz``.

Equations (read from the scanned dissertation; the extraction garbles symbols, so each reading is
rebuilt from the text and checked on a limiting case):

* Eqn 6.1 (ACAH): ``theta/delta = K w^2 / (s^2 + 2 zeta w s + w^2)``; DC gain K rad/in.
* Eqn 6.2 (heave, yaw rate): ``(w or r)/delta = K / (tau s + 1)``.
* Eqn 6.3 (TRC): ``(u or v)/delta = 10 / (5 s + 1)`` ft/s/in.
* Eqn 6.4 (notch): ``N(s) = (s^2 + 2 zeta_num w s + w^2) / (s^2 + 2 zeta_den w s + w^2)``;
  ``N(0) = N(inf) = 1`` and ``|N(jw)| = zeta_num/zeta_den`` at the notch frequency.
* Eqn 6.7 / C.28-C.29 (structural PI): ``K(s) = P (1 + R/s)``, ``R = K_I/K_P`` ~ 3-15
  (:class:`PIDFeedback`, as every feedback entry).

The LOES inverse-plant fit and the crossfeed gain (Sec. 6.1.4, Eqn 6.5) are in
:mod:`workbench.control.plant_fits`; the structural-feedback signal and App. C's closed-loop mode
(Eqns 6.6, C.30-C.34) in :mod:`workbench.control.structural_feedback`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from workbench.errors import ArchitectureError
from workbench.lti.linear_model import LinearModel

#: Sec. 6.1.3 defaults of the command models: gain (per inch of stick), natural frequency (rad/s),
#: damping, time constant (s).
COMMAND_MODEL_DEFAULTS = {
    "acah_lateral": {"gain": 0.2, "natural_frequency": 1.0, "damping": 1.0},      # Eqn 6.1, rad/in
    "acah_longitudinal": {"gain": 0.2, "natural_frequency": 1.0, "damping": 1.45},
    "heave": {"gain": 10.0, "time_constant": 0.76},                                # Eqn 6.2, ft/s/in
    "yaw": {"gain": 0.15, "time_constant": 0.7},                                   # Eqn 6.2, rad/s/in
    "trc": {"gain": 10.0, "time_constant": 5.0},                                   # Eqn 6.3, ft/s/in
}

#: Primary actuators of Sec. 6.1.1: 8 Hz, damping 0.7.
ACTUATOR_NATURAL_FREQUENCY_HZ = 8.0
ACTUATOR_DAMPING = 0.7


def static_model(D, inputs: Sequence[str], outputs: Sequence[str], name: str) -> LinearModel:
    """A block without states, ``y = D u``: a gain, a sum or a named junction of the wiring.

    Parameters
    ----------
    D : array_like, shape (n_outputs, n_inputs)
        Gains (output units per input unit).
    inputs, outputs : sequence of str
        Signal names.
    name : str
        Block name.
    """
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return LinearModel(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                       states=[], inputs=inputs, outputs=outputs, name=name)


def transfer_function_model(num, den, input: str, output: str, name: str) -> LinearModel:
    """Observable-canonical realisation of a proper SISO transfer function ``num/den``.

    Parameters
    ----------
    num, den : array_like
        Coefficients in descending powers of s (``den``'s leading zeros are dropped).
    input, output : str
        Signal names.
    name : str
        Block name; the states are ``<name>/x0``, ``<name>/x1``, ...

    Raises
    ------
    ArchitectureError
        The transfer function is improper (numerator degree above the denominator's).
    """
    num = np.atleast_1d(np.asarray(num, dtype=float))
    den = np.atleast_1d(np.asarray(den, dtype=float))
    den = np.trim_zeros(den, "f")
    n = len(den) - 1
    if len(num) > len(den):
        raise ArchitectureError(f"block {name!r} is improper (numerator degree above denominator)")
    num = np.concatenate([np.zeros(len(den) - len(num)), num]) / den[0]
    den = den / den[0]
    d0 = num[0]
    if n == 0:
        return static_model([[d0]], [input], [output], name)
    # y = d0 u + C x, observable canonical: companion in the last column
    b = num[1:] - d0 * den[1:]
    A = np.zeros((n, n))
    A[1:, :-1] = np.eye(n - 1)
    A[:, -1] = -den[1:][::-1]
    B = b[::-1].reshape(n, 1)
    C = np.zeros((1, n))
    C[0, -1] = 1.0
    return LinearModel(A, B, C, [[d0]], states=[f"{name}/x{i}" for i in range(n)],
                       inputs=[input], outputs=[output], name=name)


def _polyval_jw(coeffs, w) -> np.ndarray:
    return np.polyval(np.asarray(coeffs, dtype=float), 1j * np.asarray(w, dtype=float))


class _Block:
    """Shared behaviour: ``freqresp`` from the realisation, ``input``/``output`` names."""

    name: str

    @property
    def input(self) -> str:
        """Name of the (first) input signal."""
        return self.model().inputs[0]

    @property
    def output(self) -> str:
        """Name of the (first) output signal."""
        return self.model().outputs[0]

    def freqresp(self, w) -> np.ndarray:
        """Frequency response of the block's model, shape (len(w), n_outputs, n_inputs)."""
        return self.model().freqresp(np.atleast_1d(np.asarray(w, dtype=float)))


class _TransferFunctionBlock(_Block):
    """A SISO block given by its transfer function (:meth:`coefficients`): input ``<name>/in``,
    output ``<name>/out``, realised by :func:`transfer_function_model`."""

    def coefficients(self) -> tuple:
        """Numerator and denominator, descending powers of s."""
        raise NotImplementedError

    def model(self) -> LinearModel:
        """Observable-canonical realisation (as many states as the denominator's degree)."""
        num, den = self.coefficients()
        return transfer_function_model(num, den, f"{self.name}/in", f"{self.name}/out", self.name)

    def transfer(self, w) -> np.ndarray:
        """``num(jw)/den(jw)`` at ``w`` (rad/s)."""
        num, den = self.coefficients()
        return _polyval_jw(num, w) / _polyval_jw(den, w)


# ---------------------------------------------------------------------- command models

#: Physical ranges of block parameters (the design file's architecture): beyond them a value is a
#: typo that would overflow the closed loop. Frequencies, rad/s: far above any structural or
#: actuator mode of a rotorcraft (16 kHz).
MAX_BLOCK_FREQUENCY = 1e5
#: Damping ratios (a notch's or actuator's): heavily overdamped is ~10.
MAX_BLOCK_DAMPING = 100.0
#: Time constants and delays, s: longer than any flight.
MAX_BLOCK_TIME = 1e4
#: Gains of a block (command-model gain, inverse-plant gain, turbulence filter gain).
MAX_BLOCK_GAIN = 1e6


def _check_ranges(block: str, checks) -> None:
    """Raise a located ArchitectureError for the first ``(label, value, low, high, low_inclusive)``
    whose value is not a finite number in its range."""
    for label, value, low, high, inclusive in checks:
        ok = (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
              and (low <= value if inclusive else low < value) and value <= high)
        if not ok:
            side = ">=" if inclusive else ">"
            raise ArchitectureError(f"{label} must be a number {side} {low:g} and <= {high:g}, got {value!r}",
                                    f"block {block!r}")

@dataclass(frozen=True)
class CommandModel(_Block):
    """Command model of one axis: second order (ACAH, Eqn 6.1) or first order (Eqns 6.2-6.3).

    The model outputs the commanded response and its derivatives, which the inverse plant and
    the feedback references use: ``<name>/d0`` (commanded response: attitude in rad for ACAH,
    rate or velocity for the first-order types), ``<name>/d1`` (its derivative) and, for ACAH,
    ``<name>/d2``. Input ``<name>/stick`` (in).

    Parameters
    ----------
    order : {1, 2}
        1: ``K/(tau s + 1)``; 2: ``K w^2/(s^2 + 2 zeta w s + w^2)``.
    gain : float
        Control sensitivity K (response unit per inch of stick).
    natural_frequency : float
        w, rad/s (order 2).
    damping : float
        zeta (order 2).
    time_constant : float
        tau, s (order 1).
    name : str
        Prefix of the signal names.
    """

    order: int
    gain: float
    natural_frequency: float = 0.0
    damping: float = 0.0
    time_constant: float = 0.0
    name: str = "cm"

    def __post_init__(self):
        _check_ranges(self.name, [("gain", self.gain, -MAX_BLOCK_GAIN, MAX_BLOCK_GAIN, True),
                                  ("natural_frequency", self.natural_frequency, 0.0, MAX_BLOCK_FREQUENCY, True),
                                  ("damping", self.damping, 0.0, MAX_BLOCK_DAMPING, True),
                                  ("time_constant", self.time_constant, 0.0, MAX_BLOCK_TIME, True)])
        if self.order == 2 and not (self.natural_frequency > 0 and self.damping > 0):
            raise ArchitectureError("ACAH command model needs natural_frequency > 0 and damping > 0",
                                    f"block {self.name!r}")
        if self.order == 1 and not self.time_constant > 0:
            raise ArchitectureError("first-order command model needs time_constant > 0",
                                    f"block {self.name!r}")
        if self.order not in (1, 2):
            raise ArchitectureError("command model order must be 1 or 2", f"block {self.name!r}")

    @property
    def n_derivatives(self) -> int:
        """Number of derivative outputs beyond the command itself (1 or 2)."""
        return self.order

    def model(self) -> LinearModel:
        """State-space realisation: states the command and (order 2) its rate."""
        n = self.name
        K = self.gain
        if self.order == 2:
            wn, z = self.natural_frequency, self.damping
            A = [[0.0, 1.0], [-wn ** 2, -2 * z * wn]]
            B = [[0.0], [K * wn ** 2]]
            C = [[1.0, 0.0], [0.0, 1.0], [-wn ** 2, -2 * z * wn]]
            D = [[0.0], [0.0], [K * wn ** 2]]
            return LinearModel(A, B, C, D, states=[f"{n}/cmd", f"{n}/cmd_rate"], inputs=[f"{n}/stick"],
                               outputs=[f"{n}/d0", f"{n}/d1", f"{n}/d2"], name=n)
        tau = self.time_constant
        return LinearModel([[-1 / tau]], [[K / tau]], [[1.0], [-1 / tau]], [[0.0], [K / tau]],
                           states=[f"{n}/cmd"], inputs=[f"{n}/stick"], outputs=[f"{n}/d0", f"{n}/d1"],
                           name=n)

    def transfer(self, w) -> np.ndarray:
        """Command response ``d0/stick`` at ``w`` (rad/s) from the closed form (Eqn 6.1-6.3)."""
        if self.order == 2:
            wn, z = self.natural_frequency, self.damping
            return self.gain * wn ** 2 / _polyval_jw([1.0, 2 * z * wn, wn ** 2], w)
        return self.gain / _polyval_jw([self.time_constant, 1.0], w)


def acah_command_model(axis: str = "lateral", gain: float | None = None,
                       natural_frequency: float | None = None, damping: float | None = None,
                       name: str = "cm") -> CommandModel:
    """ACAH attitude command model, Eqn 6.1, with the Sec. 6.1.3 defaults.

    Parameters
    ----------
    axis : {"lateral", "longitudinal"}
        Selects the default damping (1.0 lateral, 1.45 longitudinal).
    gain : float, optional
        rad of attitude per inch of stick (default 0.2).
    natural_frequency : float, optional
        rad/s (default 1.0).
    damping : float, optional
        Default by axis.
    """
    d = COMMAND_MODEL_DEFAULTS[f"acah_{axis}"]
    return CommandModel(2, d["gain"] if gain is None else gain,
                        natural_frequency=d["natural_frequency"] if natural_frequency is None else natural_frequency,
                        damping=d["damping"] if damping is None else damping, name=name)


def first_order_command_model(kind: str = "heave", gain: float | None = None,
                              time_constant: float | None = None, name: str = "cm") -> CommandModel:
    """First-order rate/velocity command model: heave and yaw (Eqn 6.2) or TRC (Eqn 6.3).

    Parameters
    ----------
    kind : {"heave", "yaw", "trc"}
        Selects the Sec. 6.1.3 defaults: heave 10 ft/s/in, 0.76 s; yaw 0.15 rad/s/in, 0.7 s;
        TRC 10 ft/s/in, 5 s.
    gain, time_constant : float, optional
        Override the defaults (units as above; s).
    """
    d = COMMAND_MODEL_DEFAULTS[kind]
    return CommandModel(1, d["gain"] if gain is None else gain,
                        time_constant=d["time_constant"] if time_constant is None else time_constant,
                        name=name)


# ---------------------------------------------------------------------- delay
@dataclass(frozen=True)
class PadeDelay(_TransferFunctionBlock):
    """Equivalent time delay on the command-model signals sent to the feedback (Sec. 6.1.1),
    as a Pade approximation of ``exp(-T s)`` (``order`` states; ``|transfer| = 1`` exactly).

    Parameters
    ----------
    time : float
        Delay T, s (0 gives a unit gain).
    order : int
        Pade order (numerator and denominator degree).
    name : str
        Signal prefix: input ``<name>/in``, output ``<name>/out``.
    """

    time: float
    order: int = 2
    name: str = "delay"

    def __post_init__(self):
        _check_ranges(self.name, [("time", self.time, 0.0, MAX_BLOCK_TIME, True)])
        if self.time < 0 or self.order < 1:
            raise ArchitectureError("delay time must be >= 0 and Pade order >= 1", f"block {self.name!r}")

    def coefficients(self) -> tuple[np.ndarray, np.ndarray]:
        """Numerator and denominator of the Pade approximant (descending powers of s)."""
        if self.time == 0:
            return np.array([1.0]), np.array([1.0])
        import control

        num, den = control.pade(self.time, self.order)
        return np.asarray(num, dtype=float), np.asarray(den, dtype=float)


# ---------------------------------------------------------------------- inverse plant
@dataclass(frozen=True)
class InversePlant(_Block):
    """First-order on-axis inverse of the short-term bare-airframe response (Sec. 6.1.4).

    The bare airframe from actuator to the on-axis rate ``q`` is approximated by
    ``q/delta = K/(T s + 1)``; its inverse ``delta = (T s + 1) q / K`` is improper on its own, so
    it acts on the command model's ``q`` and ``q_dot`` (outputs ``d{order}`` and ``d{order+1}``):
    ``delta_ff = (q_cmd + T q_cmd_dot) / K``.

    Parameters
    ----------
    gain : float
        K (response unit per inch).
    time_constant : float
        T, s.
    order : int
        Which command derivative is ``q`` (1 for ACAH, where q is the rate of the commanded
        attitude; 0 for rate and velocity commands).
    fit_cost : float, optional
        LOES fit cost when fitted (CONDUIT-style, dB^2 + 0.01745 deg^2 per point).
    name : str
        Inputs ``<name>/q``, ``<name>/q_dot``; output ``<name>/out``.
    """

    gain: float
    time_constant: float
    order: int = 0
    fit_cost: float | None = None
    name: str = "inverse"

    def __post_init__(self):
        _check_ranges(self.name, [("gain", self.gain, -MAX_BLOCK_GAIN, MAX_BLOCK_GAIN, True),
                                  ("time_constant", self.time_constant, 0.0, MAX_BLOCK_TIME, True)])
        if self.gain == 0 or self.time_constant < 0:
            raise ArchitectureError("inverse plant needs a non-zero gain and time_constant >= 0",
                                    f"block {self.name!r}")

    def model(self) -> LinearModel:
        """Static map from ``(q, q_dot)`` to the feedforward actuator command."""
        return static_model([[1.0 / self.gain, self.time_constant / self.gain]],
                       [f"{self.name}/q", f"{self.name}/q_dot"], [f"{self.name}/out"], self.name)

    def transfer(self, w) -> np.ndarray:
        """``(T jw + 1)/K`` at ``w`` (rad/s): the inverse seen from ``q``."""
        return _polyval_jw([self.time_constant, 1.0], w) / self.gain

    def fitted_response(self, w) -> np.ndarray:
        """The first-order fit ``K/(T jw + 1)`` itself."""
        return self.gain / _polyval_jw([self.time_constant, 1.0], w)


# ---------------------------------------------------------------------- notch
@dataclass(frozen=True)
class Notch(_TransferFunctionBlock):
    """Notch filter, Eqn 6.4: ``(s^2 + 2 zeta_num w s + w^2) / (s^2 + 2 zeta_den w s + w^2)``
    (two states).

    Parameters
    ----------
    frequency : float
        w, rad/s (matched to the structural mode).
    damping_num, damping_den : float
        Numerator (depth) and denominator (width) damping; depth at ``w`` is
        ``zeta_num/zeta_den``.
    name : str
        Input ``<name>/in``, output ``<name>/out``.
    """

    frequency: float
    damping_num: float
    damping_den: float
    name: str = "notch"

    def __post_init__(self):
        _check_ranges(self.name, [("frequency", self.frequency, 0.0, MAX_BLOCK_FREQUENCY, False),
                                  ("damping_num", self.damping_num, 0.0, MAX_BLOCK_DAMPING, True),
                                  ("damping_den", self.damping_den, 0.0, MAX_BLOCK_DAMPING, False)])
        if not (self.frequency > 0 and self.damping_num >= 0 and self.damping_den > 0):
            raise ArchitectureError("notch needs frequency > 0, damping_num >= 0, damping_den > 0",
                                    f"block {self.name!r}")

    def coefficients(self) -> tuple[list[float], list[float]]:
        """Numerator and denominator (descending powers of s)."""
        w = self.frequency
        return [1.0, 2 * self.damping_num * w, w ** 2], [1.0, 2 * self.damping_den * w, w ** 2]


# ---------------------------------------------------------------------- feedback
@dataclass(frozen=True)
class PIDFeedback(_TransferFunctionBlock):
    """PID feedback on an error signal: ``u = [P (1 + R/(s + leak)) + D s/(tau s + 1)] e``.

    The form of every feedback entry of the architecture (Fig. 6.1). Rigid-body feedback
    (Sec. 6.1.7.1) ties the integral gain to the proportional one, ``K_I = R P``, with R = 1/5 of
    the axis' expected crossover (:func:`integral_ratio_for_crossover`). Structural PI on isolated
    modal acceleration (Eqns 6.7 and C.28-C.29) is ``K(s) = P (1 + R/s)``, no derivative, with
    R = K_I/K_P 3-15 in the final designs (10-40 good per App. C.3). A leak > 0 makes the
    integrator the lag ``1/(s + leak)`` (a washout of the integral).

    Every path is its gain times a unit-gain filter (:meth:`path_filter`): the architecture wires
    the filters of a feedback entry alone and closes each gain as one entry of its LFT, so the
    gains vary without re-realising the block; :meth:`model` is the sum of the same filters at
    this block's gains.

    Parameters
    ----------
    proportional : float
        P (actuator in per unit of the signal).
    integral_ratio : float
        R = K_I/P, rad/s (0: no integral).
    derivative : float
        D (in per signal unit per 1/s).
    derivative_filter : float
        tau of the derivative's roll-off, s.
    integral_leak : float
        leak of the integrator, rad/s (0: a pure integrator).
    name : str
        Input ``<name>/in`` (error), output ``<name>/out``.
    """

    proportional: float
    integral_ratio: float = 0.0
    derivative: float = 0.0
    derivative_filter: float = 0.01
    integral_leak: float = 0.0
    name: str = "pid"

    @staticmethod
    def path_filter(kind: str, derivative_filter: float = 0.01,
                    integral_leak: float = 0.0) -> tuple[list[float], list[float]]:
        """Unit-gain filter of one path: numerator and denominator, descending powers of s.

        Parameters
        ----------
        kind : {"P", "I", "D"}
            ``P``: 1; ``I``: ``1/(s + integral_leak)`` (rad/s); ``D``:
            ``s/(derivative_filter s + 1)`` (s).
        derivative_filter, integral_leak : float
            As the class' parameters.
        """
        if kind == "P":
            return [1.0], [1.0]
        if kind == "I":
            return [1.0], [1.0, integral_leak]
        if kind == "D":
            return [1.0, 0.0], [derivative_filter, 1.0]
        raise ArchitectureError(f"unknown feedback path {kind!r} (paths: P, I, D)")

    def path_gains(self) -> dict[str, float]:
        """Gain of each path: ``P``, ``I = R P`` (per s), ``D`` (times s)."""
        return {"P": self.proportional, "I": self.proportional * self.integral_ratio, "D": self.derivative}

    def coefficients(self) -> tuple[np.ndarray, np.ndarray]:
        """The parallel paths over a common denominator (the I and D filters only where used)."""
        gains = self.path_gains()
        num, den = np.array([gains.pop("P")]), np.array([1.0])
        for kind, gain in gains.items():
            if gain:
                n2, d2 = self.path_filter(kind, self.derivative_filter, self.integral_leak)
                num = np.polyadd(np.polymul(num, d2), np.polymul(gain * np.asarray(n2), den))
                den = np.polymul(den, d2)
        return num, den

    def transfer(self, w) -> np.ndarray:
        """``K(jw)`` at ``w`` (rad/s), from the closed form."""
        s = 1j * np.asarray(w, dtype=float)
        return self.proportional * (1 + self.integral_ratio / (s + self.integral_leak)) + self.derivative * s / (
            self.derivative_filter * s + 1)


def integral_ratio_for_crossover(crossover: float) -> float:
    """Rigid-body integral ratio K_I/K_P = crossover/5 (Sec. 6.1.7.1), rad/s."""
    return crossover / 5.0


# ---------------------------------------------------------------------- actuators, nacelles
@dataclass(frozen=True)
class Actuator(_Block):
    """Second-order primary actuator (Sec. 6.1.1): ``w^2/(s^2 + 2 zeta w s + w^2)``, 8 Hz, 0.7.

    The position and rate limits are carried for time simulation (the linear model ignores
    them; they are recorded in its metadata).

    Parameters
    ----------
    natural_frequency_hz : float
        Hz.
    damping : float
        zeta.
    position_limit : float, optional
        +- limit of the position, in.
    rate_limit : float, optional
        +- limit of the rate, in/s.
    name : str
        Input ``<name>/cmd``, outputs ``<name>/pos`` (in) and ``<name>/rate`` (in/s).
    """

    natural_frequency_hz: float = ACTUATOR_NATURAL_FREQUENCY_HZ
    damping: float = ACTUATOR_DAMPING
    position_limit: float | None = None
    rate_limit: float | None = None
    name: str = "actuator"

    def __post_init__(self):
        _check_ranges(self.name, [("natural_frequency_hz", self.natural_frequency_hz, 0.0,
                                   MAX_BLOCK_FREQUENCY / (2 * np.pi), False),
                                  ("damping", self.damping, 0.0, MAX_BLOCK_DAMPING, False)])
        if not (self.natural_frequency_hz > 0 and self.damping > 0):
            raise ArchitectureError("actuator needs natural_frequency_hz > 0 and damping > 0",
                                    f"block {self.name!r}")

    @property
    def natural_frequency(self) -> float:
        """rad/s."""
        return 2 * math.pi * self.natural_frequency_hz

    @property
    def equivalent_delay(self) -> float:
        """Low-frequency phase delay of the actuator, ``2 zeta / w`` (s)."""
        return 2 * self.damping / self.natural_frequency

    def model(self) -> LinearModel:
        """States position and rate."""
        w, z, n = self.natural_frequency, self.damping, self.name
        return LinearModel([[0.0, 1.0], [-w ** 2, -2 * z * w]], [[0.0], [w ** 2]], np.eye(2),
                           states=[f"{n}/pos", f"{n}/rate"], inputs=[f"{n}/cmd"],
                           outputs=[f"{n}/pos", f"{n}/rate"], name=n,
                           metadata={"position_limit": self.position_limit, "rate_limit": self.rate_limit})

    def transfer(self, w) -> np.ndarray:
        """Position per command at ``w`` (rad/s)."""
        wn = self.natural_frequency
        return wn ** 2 / _polyval_jw([1.0, 2 * self.damping * wn, wn ** 2], w)


@dataclass(frozen=True)
class NacelleController(_Block):
    """Nacelle angle PID controller of Sec. 6.1.2 (Fig. 6.2).

    ``torque = P (1 + R/s)(angle_cmd - angle) - D rate``; designed for an 8 rad/s, highly
    damped nacelle response (:func:`nacelle_gains`). The angle is limited to +-9 deg about the
    86 deg trim and the rate to 7.5 (printed "rad/sec"; deg/s is meant) — carried for time
    simulation in the metadata.

    Parameters
    ----------
    proportional : float
        P, torque per rad.
    integral_ratio : float
        R = K_I/P, rad/s.
    derivative : float
        D, torque per rad/s.
    trim_deg, limit_deg, rate_limit_deg_s : float
        Limits (deg, deg, deg/s).
    name : str
        Inputs ``<name>/angle_cmd``, ``<name>/angle``, ``<name>/rate``; output ``<name>/torque``.
    """

    proportional: float
    integral_ratio: float = 0.0
    derivative: float = 0.0
    trim_deg: float = 86.0
    limit_deg: float = 9.0
    rate_limit_deg_s: float = 7.5
    name: str = "nacelle"

    def model(self) -> LinearModel:
        """One integrator state (when R > 0)."""
        n, P, R, Dg = self.name, self.proportional, self.integral_ratio, self.derivative
        meta = {"trim_deg": self.trim_deg, "limit_deg": self.limit_deg,
                "rate_limit_deg_s": self.rate_limit_deg_s}
        ins = [f"{n}/angle_cmd", f"{n}/angle", f"{n}/rate"]
        if R:
            return LinearModel([[0.0]], [[1.0, -1.0, 0.0]], [[P * R]], [[P, -P, -Dg]],
                               states=[f"{n}/integral"], inputs=ins, outputs=[f"{n}/torque"], name=n,
                               metadata=meta)
        return static_model([[P, -P, -Dg]], ins, [f"{n}/torque"], n).replace(metadata=meta)


def nacelle_gains(inertia: float, damping: float = 0.0, stiffness: float = 0.0,
                  natural_frequency: float = 8.0, damping_ratio: float = 0.9) -> tuple[float, float]:
    """Proportional and derivative gains that place the nacelle ``J th'' + c th' + k th = torque``
    at ``natural_frequency`` (rad/s) and ``damping_ratio`` (Sec. 6.1.2: 8 rad/s, high damping).

    Returns
    -------
    (float, float)
        ``P = J w^2 - k`` and ``D = 2 zeta w J - c``.
    """
    w = natural_frequency
    return inertia * w ** 2 - stiffness, 2 * damping_ratio * w * inertia - damping


# ---------------------------------------------------------------------- turbulence
#: Citation of the CETI turbulence model and of what is assumed about its form.
CETI_REFERENCE = ("Lusardi, Tischler, Blanken, Labows, 'Empirically derived helicopter response "
                  "model and control system requirements for flight in turbulence', JAHS 49(3), "
                  "2004 (dissertation Ref. 106)")


@dataclass(frozen=True)
class TurbulenceFilter(_TransferFunctionBlock):
    """Shaping filter of the CETI turbulence entering at one actuator (Sec. 6.1.1).

    The CETI transfer-function form and its hover parameters are not available to us (see
    ``hq_boundaries.md``), so each axis uses a first-order low-pass on unit white noise,
    ``gain * wb / (s + wb)`` — the low-order shape CETI has (turbulence is band-limited at the
    break frequency V/L) — with gain and break frequency as parameters marked with their
    provenance.

    Parameters
    ----------
    gain : float
        Equivalent control input per unit white noise, in.
    break_frequency : float
        wb, rad/s.
    provenance : str
        Where the numbers come from ("assumed: ..." when not from a source).
    name : str
        Input ``<name>/in``, output ``<name>/out``.
    """

    gain: float
    break_frequency: float
    provenance: str = "assumed"
    name: str = "ceti"

    def __post_init__(self):
        _check_ranges(self.name, [("break_frequency", self.break_frequency, 0.0, MAX_BLOCK_FREQUENCY, False),
                                  ("gain", self.gain, -MAX_BLOCK_GAIN, MAX_BLOCK_GAIN, True)])
        if not self.break_frequency > 0:
            raise ArchitectureError("turbulence break_frequency must be > 0", f"block {self.name!r}")

    def coefficients(self) -> tuple[list[float], list[float]]:
        """Numerator and denominator (descending powers of s)."""
        return [self.gain * self.break_frequency], [1.0, self.break_frequency]

    def model(self) -> LinearModel:
        """One state; the metadata carries the provenance and :data:`CETI_REFERENCE`."""
        return super().model().replace(metadata={"provenance": self.provenance, "reference": CETI_REFERENCE})

    def transfer(self, w) -> np.ndarray:
        """``gain wb/(jw + wb)``."""
        wb = self.break_frequency
        return self.gain * wb / (1j * np.asarray(w, dtype=float) + wb)


__all__ = ["COMMAND_MODEL_DEFAULTS", "static_model", "transfer_function_model", "CommandModel",
           "acah_command_model", "first_order_command_model", "PadeDelay", "InversePlant", "Notch",
           "PIDFeedback", "integral_ratio_for_crossover", "Actuator", "NacelleController", "nacelle_gains",
           "TurbulenceFilter", "CETI_REFERENCE", "ACTUATOR_NATURAL_FREQUENCY_HZ", "ACTUATOR_DAMPING"]
