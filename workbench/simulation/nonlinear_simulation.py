"""A design's control law flown around the nonlinear aircraft from its trim (``--nonlinear``).

:class:`NonlinearClosedLoopSimulation` closes the same loop as
:class:`~workbench.simulation.closed_loop_simulation.ClosedLoopSimulation` around the nonlinear
CasADi aircraft (:class:`~workbench.aircraft.assembly.Aircraft`, the model the design's linear
plant was trimmed and linearized from, ``plant: {aircraft: ...}``) and integrates everything as
one index-1 DAE with IDAS:

* **aircraft**: ``x' = z``, ``f(z, x, u, Omega t) = 0`` (:mod:`workbench.aircraft.simulate`),
  from the trim state at azimuth 0;
* **plant inputs**: algebraic unknowns ``u = u_trim + du``, ``du`` the linear plant's input
  deviations in its own names and units (the linear model's inputs *are* the aircraft's,
  :func:`~workbench.aircraft.linearize.linearize`): each axis' actuator position (or its command
  without actuator dynamics), each nacelle loop's torque;
* **sensors**: the aircraft's outputs less their trim value ``y0`` (the mean over the trim's
  azimuths, the constant Fourier term the linear outputs are deviations from; the linear
  outputs are the aircraft's own outputs, not multi-blade coordinates, so no transform is
  needed); the rotor's periodic content stays in them, as a real sensor would see it;
* **controller**: the design's exported continuous control law
  (:meth:`Architecture.control_law`) as differential states, the nacelle loops
  (:class:`~workbench.control.blocks.NacelleController`) likewise;
* **actuators** (:class:`~workbench.control.blocks.Actuator`) with their limits about trim, as
  in the linear simulation: rate saturation holds the rate while the linear law pushes outward;
  at a position stop the position is held and the rate bled to zero with
  :data:`STOP_TIME_CONSTANT` (the linear simulation sets it to zero at once). The hard limits
  (``saturation_width=0``, the default) are right-hand sides that change form (``if_else``);
  IDAS finds the switches by its error test, without event location, so a switch time is as
  accurate as the tolerances. ``saturation_width > 0`` flies smooth (C2) limits instead
  (:func:`limited_actuator_rates`): blends in a band of that fraction of each limit just inside
  it, which never pass the limit; the time "at a limit" then counts the band. Against the hard
  limits' exact stepping an 8 Hz actuator driven into its 100 in/s rate limit and 10 in stop
  moves 0.13 in from it at width 0.04, 0.022 in at 0.01, 0.003 in at 0.0025
  (``tests/simulation/test_nonlinear_actuator.py``).

Why one DAE and not the aircraft stepped between controller samples: every IDAS restart starts
again at order 1 with tiny steps (0.01 s of LCTR2 flight: 23 steps, 0.5 s from a restart; 3.5
steps, 0.035 s in a running integration), so a restart per 1 ms step would cost ~20x the
integration. Sticks enter as a parametric linear interpolant on the same 1 ms grid the linear
simulation samples them on, so one integrator (its ~10 s symbolic Jacobian) serves every run of
one grid. Turbulence and a sampled controller are not flown here (the linear simulation has
them).

Cost (LCTR2 full-order design, 2 shared cores, rtol 1e-6): building the integrator 6-20 s (the
symbolic Jacobian of the residual), 10 s of flight after a 0.05 in roll step 42 s (4707 steps,
842 Jacobians), 8 s after a 2 in roll step 57 s. The limits are not what makes large inputs
slow: a 4 in pedal step (the yaw actuator 0.1 s at its rate limit, 0.32 s at its stop) flies
8 s in 9278 steps (48-74 s under load), with the smooth limits (width 0.01) in 9255; its first
0.5 s, which hold every switch, take 846 steps against 235 for a small input. A 4 in roll step
touches no limit (roll actuator rate at most 64 of 100 in/s) and flies 4.5 s in 4579 steps
(22 s; the roll actuator at 7.0 in against the linear 3.1), but had not finished 6 s after
6.5 CPU-minutes (nor 8 s after 13): the steps collapse as the aircraft departs after its
0.64 rad bank, not at a switch (``tests/benchmarks/bench_simulate.py``).

Outputs are recorded as deviations from ``y0`` under the linear simulation's names, so the
files, plots and comparisons take either record.
"""
from __future__ import annotations

import time
from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.simulate import IDAS_OPTIONS
from workbench.aircraft.trim import trim, trim_condition
from workbench.errors import ConfigError, ModelError
from workbench.simulation.closed_loop_simulation import MAX_STEP, ClosedLoopSimulation, SimulationResult, time_grid
from workbench.simulation.stick_inputs import StickTrace

if TYPE_CHECKING:
    from workbench.aircraft.assembly import Aircraft
    from workbench.aircraft.linearize import OperatingPoint
    from workbench.control.architecture import Architecture

__all__ = ["NonlinearClosedLoopSimulation", "trimmed_aircraft", "limited_actuator_rates", "smooth_gate", "STOP_TIME_CONSTANT", "RTOL", "ATOL"]

#: s: time constant with which a position stop bleeds the actuator's rate state to zero.
STOP_TIME_CONSTANT = 1e-3
#: IDAS tolerances of the closed loop (the error test on the differential states only).
RTOL, ATOL = 1e-6, 1e-8


def trimmed_aircraft(plant_source) -> tuple["Aircraft", "OperatingPoint"]:
    """The aircraft a design's plant was linearized from, and its trim at the plant's condition.

    Parameters
    ----------
    plant_source : PlantSource
        A design's ``plant:`` section (``design.file.plant``).

    Raises
    ------
    ConfigError
        The plant is a stored linear model (no aircraft to fly); or what loading and trimming raise.
    """
    if plant_source.aircraft is None:
        raise ConfigError("--nonlinear needs a plant given as an aircraft model (plant.aircraft); this "
                          "design's plant is a stored linear model", plant_source.where)
    aircraft = load_aircraft(plant_source.aircraft)
    cond = dict(plant_source.condition)
    nacelles = {str(k): float(v) for k, v in (cond.pop("nacelle_deg", {}) or {}).items()}
    result = trim(aircraft, trim_condition(aircraft, nacelle_deg=nacelles or None,
                                           **{k: float(v) for k, v in cond.items()}))
    return aircraft, result.point


class NonlinearClosedLoopSimulation:
    """The control law of a design closed around the nonlinear aircraft (module docstring).

    Parameters
    ----------
    architecture : Architecture
    gains : array_like
        Free gains.
    aircraft : Aircraft
        The model the architecture's plant is the linearization of.
    point : OperatingPoint
        Its trim (the start, ``u_trim`` and ``y0``).
    rtol, atol : float
        IDAS tolerances.
    position_limits : bool
        False ignores the actuators' position limits.
    saturation_width : float
        0: the hard (switched) actuator limits; above 0: the smooth limits of
        :func:`limited_actuator_rates` with bands of this fraction of each limit.

    Raises
    ------
    ConfigError
        A plant input or sensor of the design that the aircraft does not have.
    """

    def __init__(self, architecture: "Architecture", gains, aircraft: "Aircraft", point: "OperatingPoint",
                 rtol: float = RTOL, atol: float = ATOL, position_limits: bool = True,
                 saturation_width: float = 0.0):
        self.architecture, self.aircraft, self.point = architecture, aircraft, point
        self.rtol, self.atol = rtol, atol
        self.saturation_width = float(saturation_width)
        #: The linear loop at the same gains: stick axes, actuators and units are its.
        self.linear = ClosedLoopSimulation(architecture, gains, position_limits=position_limits)
        self.gains = self.linear.gains
        self.stick_axes = self.linear.stick_axes
        self.law = architecture.control_law(self.gains)
        bare = architecture.bare_plant
        missing = [s for s in (*bare.inputs, *bare.outputs) if s not in (*aircraft.inputs, *aircraft.outputs)]
        if missing:
            raise ConfigError(f"the aircraft model has no signal {missing[0]!r} of the design's linear plant",
                              architecture.source)
        self.u_trim = np.asarray(point.u, dtype=float)
        self.y_trim = np.mean([np.array(aircraft.output(point.xdot[j], point.x[j], point.u, psi)).ravel()
                               for j, psi in enumerate(point.psi)], axis=0)
        self._integrators: dict = {}
        self.build_seconds = 0.0
        self._build_dae(position_limits)

    # ------------------------------------------------------------------ the DAE
    def _build_dae(self, position_limits: bool) -> None:
        ac, arch, law = self.aircraft, self.architecture, self.law
        n, m = len(ac.states), len(ac.inputs)
        x, z, u = ca.SX.sym("x", n), ca.SX.sym("z", n), ca.SX.sym("u", m)
        t = ca.SX.sym("t")
        sticks = ca.SX.sym("sticks", len(self.stick_axes))   # replaced by the interpolant per grid
        y = ac.output(z, x, u, ca.DM(ac.azimuths(1.0)) * t) - ca.DM(self.y_trim)
        out = {o: y[i] for i, o in enumerate(ac.outputs)}
        v = ca.vertcat(*[sticks[self.stick_axes.index(s.partition("/")[0])] if s.endswith("/stick")
                         else out[s.partition(":")[2]] for s in law.inputs])
        xl = ca.SX.sym("xl", law.n_states)
        ucmd = ca.mtimes(ca.DM(law.C), xl) + ca.mtimes(ca.DM(law.D), v)
        rates = [ca.mtimes(ca.DM(law.A), xl) + ca.mtimes(ca.DM(law.B), v)]
        states, du, signals = [xl], {}, {}
        for k, (a, ax) in enumerate(arch.realised_axes.items()):
            cmd = ucmd[list(law.outputs).index(f"{a}/ucmd")]
            signals[f"{a}/ucmd"] = cmd
            if ax.actuator is None:
                du[ax.actuator_input] = signals[f"{a}/actuator"] = cmd
                continue
            act = ax.actuator
            pr = ca.SX.sym(f"act{k}", 2)
            states.append(pr)
            rates.append(limited_actuator_rates(pr[0], pr[1], cmd, act.natural_frequency, act.damping,
                                           act.position_limit if position_limits else None, act.rate_limit,
                                                self.saturation_width))
            du[ax.actuator_input] = signals[f"{a}/actuator"] = pr[0]
            signals[f"{a}/actuator_rate"] = pr[1]
        for i, nd in enumerate(arch.definition.nacelles):
            nc = nd.controller.model()
            xn = ca.SX.sym(f"nacelle{i}", nc.n_states)
            w = ca.vertcat(du.get(nd.command or f"{nd.torque}/angle_cmd", 0.0), out[nd.angle], out[nd.rate])
            states.append(xn)
            rates.append(ca.mtimes(ca.DM(nc.A), xn) + ca.mtimes(ca.DM(nc.B), w))
            du[nd.torque] = (ca.mtimes(ca.DM(nc.C), xn) + ca.mtimes(ca.DM(nc.D), w))[0]
        commands = {nd.command or f"{nd.torque}/angle_cmd" for nd in arch.definition.nacelles}
        unknown = [s for s in du if s not in ac.inputs and s not in commands]
        if unknown:
            raise ConfigError(f"the design drives {unknown[0]!r}, not an input of the aircraft model", arch.source)
        demanded = ca.vertcat(*[self.u_trim[j] + du.get(name, 0.0) for j, name in enumerate(ac.inputs)])
        xs = ca.vertcat(*states)
        self._n_loop = xs.numel()
        for a in self.stick_axes:
            signals[f"{a}/stick"] = sticks[self.stick_axes.index(a)]
        # the loop's signals and the aircraft's outputs at (t, x, z, u) for the record
        self._record_names = list(signals) + list(ac.outputs)
        self._parts = dict(x=x, z=z, u=u, t=t, xs=xs, sticks=sticks,
                           ode=ca.vertcat(z, *rates), alg=ca.vertcat(ac.residual(z, x, u, ca.DM(ac.azimuths(1.0)) * t),
                                                                     u - demanded),
                           record=ca.vertcat(*signals.values(), y))

    def _integrator(self, grid: np.ndarray, stick_grid: np.ndarray) -> tuple[ca.Function, ca.Function]:
        """IDAS over ``grid`` (output times) with the sticks interpolated on ``stick_grid``."""
        key = (grid.size, float(grid[-1]), stick_grid.size, float(stick_grid[-1]))
        if key in self._integrators:
            return self._integrators[key]
        started = time.perf_counter()
        P = self._parts
        k = len(self.stick_axes)
        values = ca.SX.sym("stick_values", k * stick_grid.size)
        if k:
            lookup = ca.interpolant("sticks", "linear", [stick_grid.tolist()], k)
            held = ca.fmin(ca.fmax(P["t"], stick_grid[0]), stick_grid[-1])
            stick_now = lookup(held, values)
        else:
            stick_now = ca.SX(0, 1)
        sub = lambda e: ca.substitute(e, P["sticks"], stick_now) if k else e
        dae = {"x": ca.vertcat(P["x"], P["xs"]), "z": ca.vertcat(P["z"], P["u"]), "p": values, "t": P["t"],
               "ode": sub(P["ode"]), "alg": sub(P["alg"])}
        opts = {**IDAS_OPTIONS, "abstol": self.atol, "reltol": self.rtol, "max_num_steps": 100000}
        integrator = ca.integrator("closed_loop", "idas", dae, 0.0, grid[1:].tolist(), opts)
        record = ca.Function("record", [P["t"], dae["x"], dae["z"], values], [sub(P["record"])])
        self.build_seconds = time.perf_counter() - started
        self._integrators[key] = (integrator, record)
        return integrator, record

    # ------------------------------------------------------------------ running
    def run(self, sticks: StickTrace | None = None, duration: float = 10.0, output_rate: float = 100.0,
            max_step: float = MAX_STEP) -> SimulationResult:
        """Fly the loop from trim.

        Parameters
        ----------
        sticks : StickTrace, optional
            Pilot inputs (in); None: none (the trim's own drift).
        duration : float
            s.
        output_rate : float
            Hz of the recorded samples (IDAS's output grid; its steps are its own).
        max_step : float
            Spacing of the stick samples the interpolant passes through, s.

        Returns
        -------
        SimulationResult
            As the linear simulation's; plant outputs are deviations from their trim value;
            ``metadata`` adds the plant (``nonlinear``), the tolerances, the IDAS statistics and
            the wall times (``integration_seconds``, ``build_seconds``).

        Raises
        ------
        ConfigError
            A stick of an axis without a command model, a bad grid.
        ModelError
            IDAS failed (with the time reached).
        """
        sticks = sticks or StickTrace(np.array([0.0, 1.0]), {}, "none")
        unknown = [a for a in sticks.values if a not in self.stick_axes]
        if unknown:
            raise ConfigError(f"axis {unknown[0]!r} takes no stick (axes with a command model: "
                              f"{', '.join(self.stick_axes)})", sticks.source or "sticks")
        h, out_sub, _, n_out = time_grid(duration, output_rate, None, max_step)
        grid = np.arange(n_out) * h * out_sub
        stick_grid = np.arange((n_out - 1) * out_sub + 1) * h
        integrator, record = self._integrator(grid, stick_grid)
        # the interpolant's values: sample-major, the axes fastest
        values = np.column_stack([sticks.sample(a, stick_grid) for a in self.stick_axes]).ravel() \
            if self.stick_axes else np.zeros(0)
        x0 = np.concatenate([self.point.x[0], np.zeros(self._n_loop)])
        z0 = np.concatenate([self.point.xdot[0], self.u_trim])
        started = time.perf_counter()
        try:
            sol = integrator(x0=x0, z0=z0, p=values)
        except RuntimeError as exc:
            raise ModelError(f"IDAS failed in the nonlinear closed loop ({exc})", self.aircraft.source) from None
        seconds = time.perf_counter() - started
        X = np.column_stack([x0, np.array(sol["xf"])])
        Z = np.column_stack([z0, np.array(sol["zf"])])
        rows = np.array([np.array(record(grid[j], X[:, j], Z[:, j], values)).ravel() for j in range(grid.size)])
        stats = {k: int(v) for k, v in integrator.stats().items() if k in ("nsteps", "netfails", "nlinsetups", "nfevals")}
        return self._result(grid, rows, sticks, h, seconds, stats)

    def _result(self, grid, rows, sticks, h, seconds, stats) -> SimulationResult:
        cols = dict(zip(self._record_names, rows.T))
        arch, lin = self.architecture, self.linear.model
        signals = {f"{a}/stick": cols[f"{a}/stick"] for a in self.stick_axes}
        for a, ax in arch.realised_axes.items():
            for s in ("ucmd", "actuator", "actuator_rate"):
                if f"{a}/{s}" in cols:
                    signals[f"{a}/{s}"] = cols[f"{a}/{s}"]
            signals[f"{a}/response"] = sum(w * cols[o] for o, w in ax.response.items())
        for o in lin.outputs:
            name = o.partition(":")[2] if o.startswith("strain:") else o
            if o not in signals and name in cols:
                signals[o] = cols[name]
        units = {k: v for k, v in lin.units.items() if k in signals}
        saturation, modes = {}, {}
        dt = float(grid[1] - grid[0])
        # at a limit: within 1e-6 of it, or inside the smooth law's band (it nears the limit asymptotically)
        near = 1.0 - max(self.saturation_width, 1e-6)
        for act in self.linear.actuators:
            if not act.limited:
                continue
            p, r = signals[f"{act.name}/actuator"], signals[f"{act.name}/actuator_rate"]
            mode = np.zeros(grid.size, dtype=np.int8)
            if act.rate_limit is not None:
                mode[np.abs(r) >= act.rate_limit * near] = 1
            if act.position_limit is not None:
                mode[np.abs(p) >= act.position_limit * near] = 2
            modes[act.name] = (mode * np.where(mode == 2, np.sign(p), np.sign(r))).astype(np.int8)
            saturation[act.name] = {"rate_s": float(np.sum(mode[:-1] == 1) * dt),
                                    "position_s": float(np.sum(mode[:-1] == 2) * dt)}
        meta = {"design": arch.name, "gains": arch.gain_table.as_dict(self.gains), "duration_s": float(grid[-1]),
                "output_rate_hz": 1.0 / dt, "internal_step_s": h, "controller": "continuous",
                "plant": f"nonlinear aircraft {self.aircraft.source} from trim (IDAS)",
                "idas": {"rtol": self.rtol, "atol": self.atol, **stats},
                "saturation_width": self.saturation_width,
                "integration_seconds": seconds, "build_seconds": self.build_seconds,
                "saturation_resolution_s": dt, "sticks": sticks.source, "turbulence_seed": None,
                "turbulence_scale": 0.0, "actuator_limits": arch.actuator_limits(),
                "position_limits_applied": self.linear.position_limits,
                "outputs": "deviations from the trim value (mean over the trim azimuths)"}
        return SimulationResult(grid, signals, units, saturation, modes, meta)


def limited_actuator_rates(p, r, cmd, w: float, zeta: float, position_limit: float | None, rate_limit: float | None,
                           width: float = 0.0):
    """``(p', r')`` of a second-order actuator with its position and rate held at their limits.

    Parameters
    ----------
    p, r, cmd : casadi.SX
        Position (actuator units), rate (units/s) and command (units).
    w : float
        Natural frequency, rad/s.
    zeta : float
        Damping ratio.
    position_limit, rate_limit : float or None
        ``+-`` limits (units, units/s); None: unlimited.
    width : float
        0: the hard (switched) law. Above 0: the smooth law (:func:`smooth_gate`), whose blends
        act in a band of this fraction of each limit just inside it (e.g. 0.01).

    Returns
    -------
    casadi.SX (2,)
        The linear law ``p' = r``, ``r' = w^2 (cmd - p) - 2 zeta w r`` where no limit acts; the rate
        held (``r' = 0``) at its limit while the law pushes outward; at a position limit with the
        command outside it ``p' = 0`` and ``r' = -r / STOP_TIME_CONSTANT`` (module docstring).
        The smooth law equals the linear law outside the bands, never passes a limit, and is
        twice continuously differentiable (the hard one jumps at every switch).
    """
    r_lin = w ** 2 * (cmd - p) - 2 * zeta * w * r
    if width > 0:
        return _smooth_limited_rates(p, r, cmd, r_lin, w, position_limit, rate_limit, float(width))
    r_dot, p_dot = r_lin, r
    if rate_limit is not None:
        R = float(rate_limit)
        r_dot = ca.if_else(ca.logic_or(ca.logic_and(r >= R, r_lin > 0), ca.logic_and(r <= -R, r_lin < 0)), 0.0, r_dot)
    if position_limit is not None:
        P = float(position_limit)
        stopped = ca.logic_or(ca.logic_and(p >= P, cmd >= P), ca.logic_and(p <= -P, cmd <= -P))
        r_dot = ca.if_else(stopped, -r / STOP_TIME_CONSTANT, r_dot)
        p_dot = ca.if_else(ca.logic_or(ca.logic_and(p >= P, r > 0), ca.logic_and(p <= -P, r < 0)), 0.0, r)
    return ca.vertcat(p_dot, r_dot)


def smooth_gate(s):
    """The C2 step ``0`` for ``s <= 0``, ``1`` for ``s >= 1``, ``6 s^5 - 15 s^4 + 10 s^3`` between.

    Parameters
    ----------
    s : casadi.SX or float
        Dimensionless distance into the blend.
    """
    c = ca.fmin(ca.fmax(s, 0.0), 1.0)
    return c ** 3 * (10.0 + c * (-15.0 + 6.0 * c))


def _held_outward(value, drive, limit, band, drive_band):
    """The factor on ``drive`` (the value's rate) that holds ``value`` at ``+-limit``.

    1 where ``|value| <= limit (1 - band)``; at the limit 0 for a drive outward, 1 for one
    inward by more than ``drive_band``; C2 in both.
    """
    inner_up = smooth_gate((limit - value) / (band * limit))       # 1 inside, 0 at +limit
    inner_down = smooth_gate((limit + value) / (band * limit))     # 1 inside, 0 at -limit
    outward_up = smooth_gate(drive / drive_band + 1.0)             # 1 for drive >= 0
    outward_down = smooth_gate(-drive / drive_band + 1.0)          # 1 for drive <= 0
    return (1.0 - (1.0 - inner_up) * outward_up) * (1.0 - (1.0 - inner_down) * outward_down)


def _smooth_limited_rates(p, r, cmd, r_lin, w, position_limit, rate_limit, width):
    """The smooth law of :func:`limited_actuator_rates` (``width`` > 0)."""
    # the drive scales of the outward switches: the rate limit and what the loop reaches in 1/w
    rate_scale = float(rate_limit) if rate_limit is not None else w * float(position_limit or 1.0)
    r_dot, p_dot = r_lin, r
    if rate_limit is not None:
        r_dot = r_lin * _held_outward(r, r_lin, float(rate_limit), width, width * w * rate_scale)
    if position_limit is not None:
        P = float(position_limit)
        # the stop: position at the limit and command beyond (less the band) bleeds the rate
        at_up = (1.0 - smooth_gate((P - p) / (width * P))) * smooth_gate((cmd - P) / (width * P) + 1.0)
        at_down = (1.0 - smooth_gate((P + p) / (width * P))) * smooth_gate((-cmd - P) / (width * P) + 1.0)
        stop = at_up + at_down
        r_dot = (1.0 - stop) * r_dot - stop * r / STOP_TIME_CONSTANT
        p_dot = r * _held_outward(p, r, P, width, width * rate_scale)
    return ca.vertcat(p_dot, r_dot)
