"""A design's closed loop flown in time: sticks and CETI turbulence in, every signal out.

:class:`ClosedLoopSimulation` takes an :class:`~workbench.control.architecture.Architecture` and
a free-gain vector and runs the loop with the actuators' position and rate limits as true
saturations (:mod:`workbench.simulation.saturating_system`):

* **continuous controller** (default): the state-space closed loop
  (:meth:`Architecture.closed_loop`, the model ``design loops`` writes as ``closed_loop.npz``),
  with each actuator's two states limited. Without saturation it *is* that model's response.
* **sampled controller** (``controller_rate`` Hz): the exported discrete control law
  (:meth:`Architecture.control_law` with ``sample_rate``: Tustin, notches prewarped, what
  ``design export-controller`` writes) reads the sensors and the sticks at each sample; its
  actuator commands are held (zero-order hold) to the next sample, while actuators, plant and
  turbulence filters run continuous. The plant side is the closed loop with every actuator's
  loop break open (``Architecture.lft.state_space`` at the gains with the break entries zero),
  restricted to the plant's, actuators' and turbulence filters' states — which the break
  separates from the controller's (checked).

Time grid: outputs every ``1 / output_rate`` s; internally a fixed step of at most
``max_step`` (1 ms by default) that divides the output (and controller) period. Sticks vary
linearly between their samples; the turbulence noise is drawn per internal step
(:mod:`workbench.simulation.turbulence`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from workbench.errors import ArchitectureError, ConfigError
from workbench.lti.linear_model import LinearModel
from workbench.simulation.saturating_system import LimitedActuator, SaturatingSystem
from workbench.simulation.stick_inputs import StickTrace
from workbench.simulation.turbulence import turbulence_noise

if TYPE_CHECKING:
    from workbench.control.architecture import Architecture

__all__ = ["ClosedLoopSimulation", "SimulationResult", "time_grid", "MAX_STEP"]

#: Default largest internal step, s: 1 kHz keeps a saturation switch's error near 1e-3 in and
#: the zero-order-hold noise's spectrum flat within 0.1 % up to 100 rad/s (sinc^2(f h)).
MAX_STEP = 1e-3


@dataclass
class SimulationResult:
    """One simulated record.

    Attributes
    ----------
    time : ndarray
        Output times, s.
    signals : dict of str to ndarray
        Every recorded signal at ``time``, in column order: ``<axis>/stick`` (in),
        ``turbulence/<axis>`` (CETI filter output at the actuator, in), ``<axis>/ucmd``,
        ``<axis>/actuator``, ``<axis>/actuator_rate``, ``<axis>/response``,
        ``<axis>/command_model``, ``strain:<s>``, then every plant output by name.
    units : dict of str to str
        Units of the signals that have them.
    saturation : dict
        Per limited actuator: ``rate_s`` and ``position_s``, the time (s) spent at each limit.
    limit_modes : dict of str to ndarray of int8
        Per limited actuator, at each output time: 0 linear, +-1 at the rate limit, +-2 at the
        position limit (the sign: which side).
    metadata : dict
        Design, gains, grid, turbulence seed, controller, inputs.
    """

    time: np.ndarray
    signals: dict
    units: dict = field(default_factory=dict)
    saturation: dict = field(default_factory=dict)
    limit_modes: dict = field(default_factory=dict)
    metadata: dict = field(default_factory=dict)

    def summary(self) -> dict:
        """RMS and peak of every signal (about zero, its own units), and the saturation times."""
        sig = {k: {"rms": float(np.sqrt(np.mean(v ** 2))), "peak": float(np.max(np.abs(v))),
                   "unit": self.units.get(k, "")} for k, v in self.signals.items()}
        return {"signals": sig, "saturation": self.saturation, **self.metadata}


def time_grid(duration: float, output_rate: float, controller_rate: float | None = None,
              max_step: float = MAX_STEP) -> tuple[float, int, int, int]:
    """The internal step and how many of them make an output and a controller period.

    Returns
    -------
    (step, output_steps, controller_steps, n_outputs)
        Internal step (s); steps per output sample and per controller sample (0 without a
        sampled controller); output samples including t = 0.

    Raises
    ------
    ConfigError
        A rate that is not positive, a duration shorter than one output period, or (with a
        sampled controller) rates that are not whole numbers of Hz.
    """
    if not (output_rate > 0 and duration > 0 and max_step > 0):
        raise ConfigError(f"duration, rates and step must be positive (duration {duration:g} s, output rate "
                          f"{output_rate:g} Hz)", "simulation")
    n_out = int(math.floor(duration * output_rate + 1e-9)) + 1
    if n_out < 2:
        raise ConfigError(f"duration {duration:g} s is shorter than one output period", "simulation")
    if controller_rate is None:
        sub = max(1, math.ceil(1.0 / (output_rate * max_step) - 1e-9))
        return 1.0 / (output_rate * sub), sub, 0, n_out
    if not controller_rate > 0 or controller_rate != round(controller_rate) or output_rate != round(output_rate):
        raise ConfigError(f"with a sampled controller the controller rate ({controller_rate:g} Hz) and the "
                          f"output rate ({output_rate:g} Hz) must be whole numbers of Hz", "simulation")
    fo, fc = int(round(output_rate)), int(round(controller_rate))
    base = math.lcm(fo, fc)
    q = max(1, math.ceil(1.0 / (base * max_step) - 1e-9))
    return 1.0 / (base * q), base // fo * q, base // fc * q, n_out


def _limited_actuators(architecture: "Architecture", states, position_limits: bool = True) -> list[LimitedActuator]:
    out = []
    for a, ax in architecture.realised_axes.items():
        if ax.actuator is None:
            continue
        n = ax.actuator.name
        out.append(LimitedActuator(a, states.index(f"{n}/pos"), states.index(f"{n}/rate"),
                                   ax.actuator.position_limit if position_limits else None, ax.actuator.rate_limit))
    return out


class ClosedLoopSimulation:
    """A design's closed loop at one gain vector, ready to fly (module docstring).

    Parameters
    ----------
    architecture : Architecture
    gains : array_like
        Free gains (``architecture.gain_names`` order).
    controller_rate : float, optional
        Hz: the sampled (Tustin) control law with a zero-order hold on its output; None: the
        continuous controller.
    position_limits : bool
        False ignores the actuators' position limits (rate limits only: the OLOP check isolates
        the rate limit its criterion is about).

    Raises
    ------
    ArchitectureError
        The plant side does not separate from the controller at the loop breaks.
    """

    def __init__(self, architecture: "Architecture", gains, controller_rate: float | None = None,
                 position_limits: bool = True):
        self.architecture = architecture
        self.gains = np.asarray(gains, dtype=float)
        self.controller_rate = controller_rate
        self.model: LinearModel = architecture.closed_loop(self.gains)
        axes = architecture.realised_axes
        #: Axes that take a stick (a command model reads it).
        self.stick_axes = tuple(a for a, ax in axes.items() if ax.command_model is not None)
        self.turbulence_axes = tuple(a for a, ax in axes.items() if ax.turbulence is not None)
        self.position_limits = position_limits
        self.actuators = _limited_actuators(architecture, list(self.model.states), position_limits)
        if controller_rate is not None:
            self.law = architecture.control_law(self.gains, sample_rate=controller_rate)
            self.plant_side = self._plant_side()

    # ------------------------------------------------------------------ the sampled case's parts
    def _plant_side(self) -> LinearModel:
        """Actuators, plant and turbulence filters: the loop with every break open."""
        arch = self.architecture
        gamma = arch.gamma(self.gains)
        gamma[list(arch.lft.break_use.values())] = 0.0
        A, B, C, D, outs, _, _ = arch.lft.state_space(gamma)
        states = list(self.model.states)
        own = set(arch.plant.states)
        for ax in arch.realised_axes.values():
            for block in (ax.actuator, ax.turbulence):
                if block is not None:
                    own |= {s for s in states if s.startswith(f"{block.name}/")}
        keep = [i for i, s in enumerate(states) if s in own]
        rest = [i for i, s in enumerate(states) if s not in own]
        controller_outputs = {f"{a}/ucmd" for a in arch.realised_axes} | {f"{a}/command_model"
                                                                         for a in arch.realised_axes}
        rows = [i for i, o in enumerate(outs) if o not in controller_outputs]
        if np.any(A[np.ix_(keep, rest)]) or np.any(C[np.ix_(rows, rest)]):
            raise ArchitectureError("the plant side does not separate from the controller at the loop "
                                    "breaks; simulate with the continuous controller", arch.name)
        ins = list(self.model.inputs)
        return LinearModel(A[np.ix_(keep, keep)], B[keep], C[np.ix_(rows, keep)], D[rows],
                           states=[states[i] for i in keep], inputs=ins, outputs=[outs[i] for i in rows],
                           units=dict(self.model.units), name=f"{arch.name} plant side")

    # ------------------------------------------------------------------ running
    def run(self, sticks: StickTrace | None = None, duration: float = 10.0, output_rate: float = 100.0,
            turbulence_seed: int | None = None, turbulence_scale: float = 1.0, max_step: float = MAX_STEP,
            noise: np.ndarray | None = None) -> SimulationResult:
        """Fly the loop from rest.

        Parameters
        ----------
        sticks : StickTrace, optional
            Pilot inputs (in); None: no stick input.
        duration : float
            s.
        output_rate : float
            Hz of the recorded samples.
        turbulence_seed : int, optional
            Seed of the unit white noise driving every turbulence filter (None: no turbulence).
        turbulence_scale : float
            Multiplies the noise (1: the intensity the RMS spec assumes, ``input_psd`` 1).
        max_step : float
            Largest internal step, s.
        noise : ndarray, optional
            The noise samples per internal step instead of the seeded draw (a replay of a
            recorded turbulence sequence).

        Raises
        ------
        ConfigError
            A stick of an axis without a command model, a bad grid, a design without turbulence
            filters asked for turbulence.
        """
        sticks = sticks or StickTrace(np.array([0.0, 1.0]), {}, "none")
        unknown = [a for a in sticks.values if a not in self.stick_axes]
        if unknown:
            raise ConfigError(f"axis {unknown[0]!r} takes no stick (axes with a command model: "
                              f"{', '.join(self.stick_axes)})", sticks.source or "sticks")
        h, out_sub, ctrl_sub, n_out = time_grid(duration, output_rate, self.controller_rate, max_step)
        K = (n_out - 1) * out_sub
        t = np.arange(K + 1) * h
        if noise is None and turbulence_seed is not None:
            if not self.turbulence_axes:
                raise ConfigError("the design has no turbulence filters (architecture.turbulence)",
                                  self.architecture.name)
            noise = turbulence_noise(turbulence_seed, h, K + 1, turbulence_scale)
        ins = list(self.model.inputs)
        U = np.zeros((K + 1, len(ins)))
        for a in self.stick_axes:
            U[:, ins.index(f"{a}/stick")] = sticks.sample(a, t)
        if noise is not None:
            U[:, ins.index("turbulence")] = noise[:K + 1]
        held = [ins.index("turbulence")] + [i for i, s in enumerate(ins) if s.startswith("turbulence/")]
        if self.controller_rate is None:
            system = SaturatingSystem(self.model.A, self.model.B, self.actuators, h, held)
            X, modes = system.advance(np.zeros(self.model.n_states), U)
            out = X[::out_sub] @ self.model.C.T + U[::out_sub] @ self.model.D.T
            names, record = list(self.model.outputs), out
        else:
            names, record, modes = self._run_sampled(U, h, ctrl_sub, out_sub, held)
        return self._result(t, U, names, record, modes, h, out_sub, sticks, turbulence_seed, turbulence_scale,
                            noise is not None)

    def _run_sampled(self, U, h, ctrl_sub, out_sub, held):
        """Law sampled every ``ctrl_sub`` steps, its command held; the plant side continuous."""
        ps, law = self.plant_side, self.law
        ins = list(ps.inputs)
        inject = [ins.index(f"{a}/injection") for a in self.architecture.realised_axes]
        law_in = [f"{a}/stick" for a in self.stick_axes if f"{a}/stick" in law.inputs]
        sensors = [s.partition(":")[2] for s in law.inputs if s not in law_in]
        y_rows = ps.output_index(sensors)
        stick_cols = [ins.index(s) for s in law_in]
        order = law.input_index(law_in + [f"y:{s}" for s in sensors])
        Ad, Bd, Cd, Dd = law.A, law.B[:, order], law.C, law.D[:, order]
        law_out = [list(law.outputs).index(f"{a}/ucmd") for a in self.architecture.realised_axes]
        system = SaturatingSystem(ps.A, ps.B, _limited_actuators(self.architecture, list(ps.states), self.position_limits), h,
                                  sorted(set(held) | set(inject)))
        K = U.shape[0] - 1
        X = np.zeros((K + 1, ps.n_states))
        modes = np.zeros((K + 1, len(system.actuators)), dtype=np.int8)
        Up = U.copy()
        xc, mode = np.zeros(law.n_states), None
        command = np.zeros(len(inject))
        for k in range(0, K, ctrl_sub):
            # sensors sampled before the new command is out (the held one still acts)
            y = ps.C[y_rows] @ X[k] + ps.D[y_rows] @ Up[k]
            v = np.concatenate([U[k, stick_cols], y])
            command = (Cd @ xc + Dd @ v)[law_out]
            xc = Ad @ xc + Bd @ v
            end = min(k + ctrl_sub, K)
            Up[k:end + 1, inject] = command
            Xk, Mk = system.advance(X[k], Up[k:end + 1], mode)
            X[k:end + 1], modes[k:end + 1] = Xk, Mk
            mode = list(Mk[-1])
        record = X[::out_sub] @ ps.C.T + Up[::out_sub] @ ps.D.T
        names = list(ps.outputs)
        # the law's output (the held command) and the command models (a fixed path, no loop)
        extra = {f"{a}/ucmd": Up[::out_sub, i] for a, i in zip(self.architecture.realised_axes, inject)}
        for a in self.stick_axes:
            cm = self.architecture.loop_model("command_model", a, self.gains)
            cm_sys = SaturatingSystem(cm.A, cm.B, [], h)
            u = U[:, [list(self.model.inputs).index(f"{a}/stick")]]
            extra[f"{a}/command_model"] = (cm_sys.advance(np.zeros(cm.n_states), u)[0][::out_sub] @ cm.C.T
                                           + u[::out_sub] @ cm.D.T)[:, 0]
        names = list(extra) + names
        record = np.column_stack([*extra.values(), record])
        return names, record, modes

    def _turbulence_at_actuators(self, U, h, out_sub) -> dict:
        """Each axis' CETI filter output (in at the actuator) at the output times."""
        col = list(self.model.inputs).index("turbulence")
        out = {}
        for a in self.turbulence_axes:
            f = self.architecture.realised_axes[a].turbulence.model()
            X, _ = SaturatingSystem(f.A, f.B, [], h, [0]).advance(np.zeros(f.n_states), U[:, [col]])
            out[f"turbulence/{a}"] = (X[::out_sub] @ f.C.T)[:, 0]
        return out

    def _result(self, t, U, names, record, modes, h, out_sub, sticks, seed, scale, turbulent) -> SimulationResult:
        ins = list(self.model.inputs)
        signals = {f"{a}/stick": U[::out_sub, ins.index(f"{a}/stick")] for a in self.stick_axes}
        if turbulent:
            signals.update(self._turbulence_at_actuators(U, h, out_sub))
        cols = {n: record[:, j] for j, n in enumerate(names)}
        first = [f"{a}/{s}" for a in self.architecture.realised_axes
                 for s in ("ucmd", "actuator", "actuator_rate", "response", "command_model")]
        signals.update({n: cols[n] for n in first if n in cols})
        signals.update({n: v for n, v in cols.items() if n not in signals})
        units = {k: v for k, v in self.model.units.items() if k in signals}
        for a, ax in self.architecture.realised_axes.items():
            u = self.model.units.get(ax.actuator_input)
            if u:
                units.update({f"{a}/ucmd": u, f"{a}/actuator": u, f"{a}/actuator_rate": f"{u}/s",
                              f"turbulence/{a}": u})
            units[f"{a}/stick"] = "in"
            if len(ax.response) == 1 and next(iter(ax.response)) in self.model.units:
                units[f"{a}/response"] = units[f"{a}/command_model"] = self.model.units[next(iter(ax.response))]
        saturation, limit_modes = {}, {}
        actuators = [a for a in self.actuators if a.limited]
        for j, act in enumerate(actuators):
            m = np.abs(modes[:-1, j])
            saturation[act.name] = {"rate_s": float(np.sum(m == 1) * h), "position_s": float(np.sum(m == 2) * h)}
            limit_modes[act.name] = modes[::out_sub, j]
        arch = self.architecture
        meta = {"design": arch.name, "gains": arch.gain_table.as_dict(self.gains),
                "duration_s": float(t[-1]), "output_rate_hz": 1.0 / (h * out_sub), "internal_step_s": h,
                "controller": ("continuous" if self.controller_rate is None else
                               f"discrete (Tustin) at {self.controller_rate:g} Hz, zero-order hold on its output"),
                "sticks": sticks.source, "turbulence_seed": seed, "turbulence_scale": scale if turbulent else 0.0,
                "actuator_limits": arch.actuator_limits(), "position_limits_applied": self.position_limits}
        return SimulationResult(t[::out_sub], signals, units, saturation, limit_modes, meta)
