"""The ``design`` command: thin — it parses arguments, calls the package, prints.

Every error a user can cause is a :class:`workbench.WorkbenchError`; it is printed as one line
(``design: error: <location>: <message>``) and the command exits with status 2, without a
traceback.
"""
from __future__ import annotations

import argparse
import json
import sys
import warnings
from typing import Sequence

import numpy as np

from workbench.errors import WorkbenchError, WorkbenchWarning

def _cmd_model_list(args) -> int:
    from workbench.lti import list_models, load_model

    from rich.console import Console
    from rich.table import Table

    table = Table(title="Published linear models (models/published)")
    for col in ("name", "states", "inputs", "source"):
        table.add_column(col)
    rows = []
    for name in list_models():
        m = load_model(name)
        rows.append({"name": name, "states": list(m.states), "inputs": list(m.inputs),
                     "source": m.metadata.get("source", "")})
        table.add_row(name, " ".join(m.states), " ".join(m.inputs), rows[-1]["source"])
    if args.format == "json":
        print(json.dumps(rows, indent=2))
    else:
        Console(width=160).print(table)
    return 0


def _cmd_model_show(args) -> int:
    from workbench.lti import load_model

    model = load_model(args.model)
    if args.static_elastic or args.eliminate:
        elastic = args.eliminate.split(",") if args.eliminate else list(model.metadata.get("elastic_states", []))
        if not elastic:
            raise WorkbenchError("model has no elastic states to eliminate; name them with --eliminate",
                                 f"model {model.name!r}")
        model = model.quasi_static(elastic)
    from workbench.lti.structural import derivative_row_labels, derivative_table

    # every state equation, every state and input column: rows under their force/moment letter
    # (or a mode's name) where the state names are the conventional ones, else d(<state>)/dt
    table = derivative_table(model)
    modes = model.modes() if args.modes else None
    if args.format == "json":
        out = {"name": model.name, "states": list(model.states), "inputs": list(model.inputs),
               "outputs": list(model.outputs), "derivatives": table,
               "row_labels": derivative_row_labels(model), "A": model.A.tolist(), "B": model.B.tolist(),
               "units": dict(model.units), "metadata": {k: v for k, v in model.metadata.items()}}
        if modes is not None:
            out["modes"] = modes.to_dict(orient="records")
        print(json.dumps(out, indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    title = f"{model.name}: stability and control derivatives"
    if model.metadata.get("source"):
        title += f" ({model.metadata['source']})"
    tab = Table(title=title)
    tab.add_column("eqn")
    cols = list(next(iter(table.values()), {}))
    for c in cols:
        tab.add_column(c, justify="right")
    cells = {row: [f"{entries[c]:.4g}" if entries[c] else "0" for c in cols] for row, entries in table.items()}
    for row, texts in cells.items():
        tab.add_row(row, *texts)
    # wide enough that no cell wraps, however many states (a terminal then wraps the lines)
    widths = [max([len(c)] + [len(t[k]) for t in cells.values()]) for k, c in enumerate(cols)]
    console = Console(width=max(160, 4 + max(map(len, table), default=3) + sum(w + 3 for w in widths)))
    if table:
        console.print(tab)
    console.print(f"outputs: {', '.join(model.outputs)}")
    if modes is not None:
        mt = Table(title="modes")
        for c in ("frequency [rad/s]", "damping", "real", "imag", "dominant states"):
            mt.add_column(c)
        for _, r in modes.iterrows():
            mt.add_row(f"{r.frequency:.4g}", f"{r.damping:.4g}", f"{r.real:.4g}", f"{r.imag:.4g}", r.dominant)
        console.print(mt)
    return 0


def _cmd_model_import(args) -> int:
    from workbench.lti import load_model
    from workbench.lti.model_files import write_model

    from workbench.config import check_writable

    check_writable(args.out, location=f"--out {args.out}")
    model = load_model(args.file)
    path = write_model(model, args.out)
    print(f"{model} -> {path}")
    return 0


def _print_json(data) -> None:
    print(json.dumps(data, indent=2, default=_json_default))


def _json_default(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    return str(obj)


def _print_document(doc: dict, fmt: str) -> None:
    """A result mapping as JSON, or as ``key value`` lines (one level of nesting flattened)."""
    if fmt == "json":
        _print_json(doc)
        return
    for key, value in doc.items():
        if isinstance(value, dict):
            for k, v in value.items():
                print(f"{key + '.' + str(k):28s} {v}")
        elif not isinstance(value, list):
            print(f"{key:28s} {value}")


def _spec_table(doc, title: str) -> None:
    from rich.console import Console
    from rich.table import Table

    colours = {1: "green", 2: "yellow", 3: "red"}
    tab = Table(title=title)
    for col in ("spec", "type", "normalized", "level", "raw"):
        tab.add_column(col, justify="right" if col in ("normalized", "level") else "left")
    for row in doc["specs"]:
        raw = row["raw"]
        raw_text = (", ".join(f"{k}={v:.4g}" if isinstance(v, (int, float)) else f"{k}={v}"
                              for k, v in raw.items() if not isinstance(v, (list, dict)))
                    if isinstance(raw, dict) else f"{raw:.4g}" if isinstance(raw, (int, float)) else str(raw))
        tab.add_row(row["key"], row["type"], f"{row['normalized']:+.3f}",
                    f"[{colours[row['level']]}]{row['level']}[/]", raw_text[:70])
    console = Console(width=140)
    console.print(tab)
    gains = ", ".join(f"{k}={v:.5g}" for k, v in doc["gains"].items())
    console.print(f"gains: {gains}")
    console.print(doc["message"])


def _cmd_run(args) -> int:
    """``design run``: optimise, write result.json, render report.html; then the spec table and
    the times: optimisation, and the whole command's wall time with its load and report shares
    (result.json's ``timings`` hold all but the report's, which is known only after it is written)."""
    import time

    started = time.perf_counter()
    from workbench.optimize.run import run_design

    loaded = {}
    out, doc = run_design(args.design, out_dir=args.out, quiet=args.quiet or not sys.stderr.isatty(),
                          max_iterations=args.max_iter, gains_file=args.gains,
                          also_writes=() if args.no_report else ("report.html",), started=started,
                          loaded=loaded)
    report_started = time.perf_counter()
    if not args.no_report:
        # the report reads the design just optimised (the same file: no second load)
        design = loaded.get("design")
        _report_after(out, "result.json", None if design is None else (lambda path: design))
    finished = time.perf_counter()
    if not args.quiet:
        _spec_table(doc, f"{doc['design']['name']}: optimised")
        times = doc["timings"]
        shares = [f"load {times['load_s']:.1f} s"]
        if doc["initial_gains_source"] == "heuristic":   # it evaluates the loops: worth its own share
            shares.append(f"initial gains {times['initial_s']:.1f} s")
        if not args.no_report:
            shares.append(f"report {finished - report_started:.1f} s")
        print(f"wrote {out / 'result.json'}" + ("" if args.no_report else f" and {out / 'report.html'}"))
        print(f"optimised in {times['optimize_s']:.1f} s; {finished - started:.1f} s in all ({', '.join(shares)})")
    return 0


def _report_after(folder, written: str, load_design=None) -> None:
    """Render ``report.html`` in ``folder`` after ``written`` is safely there: a report that
    cannot be written does not lose the result, and the message says so."""
    from workbench.errors import OutputError
    from workbench.report.html import write_report

    try:
        write_report([folder], folder / "report.html", load_design=load_design)
    except OutputError as exc:
        raise OutputError(f"{exc.message}; {folder / written} was written: render the report later "
                          f"with design report {folder} --out FILE", exc.location) from None


def _cmd_evaluate(args) -> int:
    from workbench.optimize.run import evaluate_design

    doc = evaluate_design(args.design, gains_file=args.gains)
    if args.format == "json":
        _print_json(doc)
    else:
        _spec_table(doc, f"{doc['design']['name']}: evaluated at {doc['initial_gains_source']} gains")
    return 0


def _cmd_loops(args) -> int:
    from workbench.design import export_loops

    paths = export_loops(args.design, args.out, gains=args.gains, minimal=args.minimal)
    for path in paths:
        print(path)
    return 0


def _cmd_export_controller(args) -> int:
    from workbench.control.control_law import export_controller
    from workbench.design import load_design

    if args.sample_rate is not None and not args.sample_rate > 0:
        raise WorkbenchError(f"--sample-rate must be a positive number of Hz, got {args.sample_rate:g}",
                             "command line")
    design = load_design(args.design)
    free = design.initial_gains if args.gains is None else design.gains_from_file(args.gains)
    for path in export_controller(design.architecture, free, args.out, sample_rate=args.sample_rate,
                                  fmt=args.format):
        print(path)
    return 0


def _cmd_simulate(args) -> int:
    from workbench.report.simulation_figures import write_simulation_figures
    from workbench.simulation.simulation_files import simulate_design

    for flag, value in (("--duration", args.duration), ("--rate", args.rate), ("--output-rate", args.output_rate)):
        if value is not None and not value > 0:
            raise WorkbenchError(f"{flag} must be positive, got {value:g}", "command line")
    gains = ([args.gains] if args.gains else []) + list(args.compare or []) or None
    runs, written = simulate_design(args.design, args.out, gains=gains, input_csv=args.input, step=args.step,
                                    turbulence_seed=args.turbulence, duration=args.duration,
                                    output_rate=args.output_rate, controller_rate=args.rate,
                                    nonlinear=args.nonlinear)
    written += write_simulation_figures(runs, args.out)
    for label, result in runs:
        sat = ", ".join(f"{a} {v['rate_s']:.2f} s rate / {v['position_s']:.2f} s position"
                        for a, v in result.saturation.items())
        print(f"{label}: {result.time[-1]:g} s; at the limits: {sat or 'no limited actuator'}")
        if "integration_seconds" in result.metadata:
            print(f"{label}: nonlinear aircraft, IDAS {result.metadata['integration_seconds']:.1f} s "
                  f"(+ {result.metadata['build_seconds']:.1f} s building the integrator)")
    for path in written:
        print(path)
    return 0


def _cmd_report(args) -> int:
    from workbench.report.html import write_report

    path = write_report(args.results, args.out, simulation_dirs=args.simulation or ())
    print(path)
    return 0


def _cmd_dmo(args) -> int:
    from workbench.optimize.dmo import run_dmo
    from workbench.optimize.executors import make_executor

    quiet = args.quiet or not sys.stderr.isatty()
    # DMO steps are sequential (each starts from the previous step's gains): in this process
    # unless --workers / --scheduler ask otherwise
    with make_executor(args.workers, args.scheduler, default_workers=1) as executor:
        outcome = run_dmo(args.design, out_dir=args.out, steps=args.steps, step_percent=args.step,
                          start_percent=args.start, resume=args.resume, executor=executor, quiet=quiet,
                          also_writes=() if args.no_report else ("report.html",))
    if not args.no_report and (outcome.directory / "result.json").exists():
        _report_after(outcome.directory, "dmo.csv")
    if not args.quiet:
        moved = ", ".join(f"{k} {v:+g} %" for k, v in outcome.moved_boundaries.items())
        meets = ", ".join(f"{k} up to {v:+.3g} %" for k, v in outcome.baseline_meets.items())
        print(f"DMO start margins{' (auto: first step the baseline misses)' if outcome.auto_start else ''}: "
              f"{moved}; the baseline meets {meets}")
        # "Pareto-optimal" only for a DMO that reached its own end, not one --steps stopped
        print(f"{outcome.end_reason}; {outcome.best_step_label}: "
              f"{'none' if outcome.best_step is None else outcome.best_step}")
        print(f"wrote {outcome.directory / 'dmo.csv'} ({len(outcome.table)} steps, "
              f"{len([s for s in outcome.computed_steps if s >= 0])} computed now)")
    return 0


def _cmd_sweep(args) -> int:
    from workbench.optimize.executors import make_executor
    from workbench.optimize.sweep import run_sweep

    quiet = args.quiet or not sys.stderr.isatty()
    with make_executor(args.workers, args.scheduler) as executor:
        out, table = run_sweep(args.design, args.param, out_dir=args.out, executor=executor, quiet=quiet)
    if not args.quiet:
        print(f"wrote {out / 'sweep.csv'} ({len(table)} points, {int(table['success'].sum())} successful)")
    return 0


def _cmd_specs(args) -> int:
    from rich.console import Console
    from rich.table import Table

    from workbench.specs.library import format_value, spec_library, spec_reference

    console = Console(width=160)
    if args.set is not None:
        from workbench.design.spec_sets import describe_set_file

        print(describe_set_file(args.set, args.axes.split(",") if args.axes else None))
        return 0
    if args.name is None:
        rows = spec_library()
        if args.format == "json":
            _print_json(rows)
            return 0
        tab = Table(title="Spec library (design specs NAME: parameters and Level boundaries)")
        for col in ("spec", "family", "default type", "description"):
            tab.add_column(col)
        for r in rows:
            tab.add_row(r["name"], r["family"], r["default_type"], r["description"])
        console.print(tab)
        return 0
    ref = spec_reference(args.name)
    if args.format == "json":
        _print_json(ref)
        return 0
    console.print(f"{ref['name']} ({ref['family']}, default type {ref['default_type']}): {ref['description']}")
    tab = Table(title=f"{ref['name']}: parameters")
    for col in ("parameter", "default", "units", "meaning", "provenance"):
        tab.add_column(col)
    for p in ref["parameters"]:
        tab.add_row(p["name"], format_value(p["default"]), p["units"], p["meaning"], p["provenance"])
    console.print(tab)
    tab = Table(title=f"{ref['name']}: Level 1/2 and 2/3 boundaries (per axis where it differs)")
    for col in ("axis", "parameter", "level", "value", "units", "provenance"):
        tab.add_column(col)
    for b in ref["boundaries"]:
        tab.add_row(b["axis"], b["parameter"], b["level"], format_value(b["value"]), b["units"], b["provenance"])
    console.print(tab)
    return 0


def _condition_args(p) -> None:
    p.add_argument("--speed", type=float, default=0.0, metavar="KT", help="airspeed, kt (default 0: hover)")
    p.add_argument("--climb", type=float, default=0.0, metavar="DEG", help="flight-path angle, deg")
    p.add_argument("--turn-rate", type=float, default=0.0, metavar="DEG_S", help="turn rate, deg/s")
    p.add_argument("--nacelle", action="append", default=[], metavar="NAME=DEG",
                   help="nacelle angle of a named nacelle body, deg (repeatable)")


def _nacelles(args) -> dict[str, float] | None:
    out = {}
    for item in args.nacelle:
        name, sep, value = item.partition("=")
        try:
            out[name] = float(value)
        except ValueError:
            sep = ""
        if not sep or not name:
            raise WorkbenchError(f"--nacelle expects NAME=DEG, got {item!r}", "command line")
    return out or None


def _cmd_trim(args) -> int:
    from workbench.cli.aircraft import trim_command

    doc = trim_command(args.model, speed_kt=args.speed, climb_deg=args.climb, turn_rate_deg_s=args.turn_rate,
                       nacelle_deg=_nacelles(args))
    _print_document(doc, args.format)
    return 0


def _cmd_linearize(args) -> int:
    from workbench.cli.aircraft import linearize_command

    model = linearize_command(args.model, out_path=args.out, speed_kt=args.speed, climb_deg=args.climb,
                              turn_rate_deg_s=args.turn_rate, reduce=args.reduce, nacelle_deg=_nacelles(args))
    print(f"{model} -> {args.out}")
    return 0


def _cmd_modes(args) -> int:
    from workbench.cli.aircraft import modes_command

    frame = modes_command(args.model, speed_kt=args.speed)
    if args.format == "json":
        _print_json(frame.to_dict(orient="records"))
    else:
        print(frame.to_string(index=False))
    return 0


def _cmd_rotor(args) -> int:
    from workbench.cli.rotor import rotor_command

    doc = rotor_command(args.rotor, thrust_lb=args.thrust, collective_deg=args.collective, mu=args.mu)
    _print_document(doc, args.format)
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``design`` command (all sub-commands)."""
    parser = argparse.ArgumentParser(
        prog="design",
        description="Flight-control design workbench for flexible rotorcraft: models, loops, "
                    "handling-qualities specifications, gain optimisation, reports.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", help="what to do")
    sub.required = True

    model = sub.add_parser("model", help="list, inspect and convert linear models")
    model_sub = model.add_subparsers(dest="model_command", metavar="ACTION", help="what to do with models")
    model_sub.required = True
    p = model_sub.add_parser("list", help="list the published linear models")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_model_list)
    p = model_sub.add_parser("show", help="print a model's stability and control derivatives: "
                                          "every row and column of A and B")
    p.add_argument("model", metavar="NAME_OR_PATH",
                   help="published model name, or a .yaml/.yml/.mat/.npz model file")
    p.add_argument("--static-elastic", action="store_true",
                   help="quasi-static reduction of the elastic states first (Eqns 5.23-5.24)")
    p.add_argument("--eliminate", metavar="STATES", default=None,
                   help="comma-separated states to eliminate quasi-statically (implies --static-elastic)")
    p.add_argument("--modes", action="store_true", help="also print frequency, damping and dominant states")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_model_show)
    p = model_sub.add_parser("import", help="convert a model file (state-space YAML, .mat, .npz) or a "
                                            "published model into a .npz, .yaml or .mat model file")
    p.add_argument("file", metavar="FILE",
                   help="model to read: a .yaml/.yml/.mat/.npz file or a published model name")
    p.add_argument("--out", metavar="MODEL.npz|MODEL.yaml|MODEL.mat", required=True,
                   help="file to write; its suffix picks the format")
    p.set_defaults(func=_cmd_model_import)

    p = sub.add_parser("run", help="optimise a design's gains; write result.json and report.html")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file (docs/design_file.md)")
    p.add_argument("--out", metavar="DIR", default=None, help="output folder (default reports/<design name>/)")
    p.add_argument("--quiet", action="store_true", help="no progress display or summary")
    p.add_argument("--max-iter", type=_positive_int, default=None, metavar="N",
                   help="iteration limit per stage (a whole number >= 1)")
    p.add_argument("--gains", metavar="result.json", default=None, help="start from these gains")
    p.add_argument("--no-report", action="store_true", help="write result.json only")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("evaluate", help="the spec table of a design at given gains, without optimising")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file (docs/design_file.md)")
    p.add_argument("--gains", metavar="result.json", default=None,
                   help="evaluate at the gains of this result file (default: the design's initial gains)")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_evaluate)

    p = sub.add_parser("loops", help="export every analysed loop of a design as LinearModel .npz files",
                       description="Export every analysed loop of a design as LinearModel .npz files. By "
                                   "default each is the full realisation: every state of the closed loop, "
                                   "named, most of them unreachable or unseen on a single path. --minimal "
                                   "writes the broken, command and disturbance loops as minimal "
                                   "realisations instead (same transfer function, fewer states).")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file (docs/design_file.md)")
    p.add_argument("--gains", metavar="result.json", default=None,
                   help="close the loops with the gains of this result file (default: the design's initial gains)")
    p.add_argument("--out", metavar="DIR", required=True, help="folder the .npz files are written to")
    p.add_argument("--minimal", action="store_true",
                   help="write minimal realisations of the broken, command and disturbance loops (only "
                        "their controllable and observable states, as minimal_1..; same frequency response, "
                        "small enough for polynomial margin methods); closed_loop.npz stays full")
    p.set_defaults(func=_cmd_loops)

    p = sub.add_parser("export-controller", help="write the designed control law (per axis and in full) as "
                                                 "state-space models, continuous and Tustin-discretised")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file (docs/design_file.md)")
    p.add_argument("--gains", metavar="result.json", default=None,
                   help="the gains of this result file (default: the design's initial gains)")
    p.add_argument("--out", metavar="DIR", required=True,
                   help="folder for controller.json, control_law[_<axis>][_discrete].<fmt>, nacelle<i>.<fmt>")
    p.add_argument("--sample-rate", type=float, default=None, metavar="HZ",
                   help="also write the discrete laws (Tustin, each notch prewarped at its frequency)")
    p.add_argument("--format", choices=("npz", "mat"), default="npz", help="model file format")
    p.set_defaults(func=_cmd_export_controller)

    p = sub.add_parser("simulate", help="fly a design's closed loop in time: sticks, CETI turbulence, actuator "
                                        "saturations; write simulation.csv, simulation.json and figures")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file (docs/design_file.md)")
    p.add_argument("--gains", metavar="result.json", default=None,
                   help="the gains of this result file (default: the design's initial gains)")
    p.add_argument("--compare", nargs="+", metavar="result.json", default=None,
                   help="replay the same sticks and turbulence through each of these gain sets, after the "
                        "--gains set if given (one folder each)")
    inputs = p.add_mutually_exclusive_group()
    inputs.add_argument("--input", metavar="STICK.csv", default=None,
                        help="stick trace: time [s] then one column per stick [in], named by axis or stick")
    inputs.add_argument("--step", metavar="AXIS[=AMPLITUDE]", default=None, help="a step of AMPLITUDE in (default 1)")
    p.add_argument("--turbulence", type=int, metavar="SEED", default=None,
                   help="CETI turbulence: unit white noise of this seed through the design's turbulence filters")
    p.add_argument("--duration", type=float, metavar="S", default=None,
                   help="seconds (default: the stick file's length, else 10)")
    p.add_argument("--rate", type=float, metavar="HZ", default=None,
                   help="sample the controller at HZ (the exported Tustin law, zero-order hold on its output); "
                        "default continuous")
    p.add_argument("--output-rate", type=float, metavar="HZ", default=100.0, help="recorded samples per s (100)")
    p.add_argument("--nonlinear", action="store_true",
                   help="close the control law around the nonlinear aircraft of plant.aircraft, from its trim "
                        "(IDAS; continuous controller, no turbulence)")
    p.add_argument("--out", metavar="DIR", required=True, help="folder for the records and figures")
    p.set_defaults(func=_cmd_simulate)

    p = sub.add_parser("report", help="render the HTML report of one or more result folders")
    p.add_argument("results", nargs="+", metavar="RESULT_DIR",
                   help="folder(s) holding a result.json; several are compared in one report")
    p.add_argument("--out", metavar="FILE", default=None,
                   help="the HTML file (default: RESULT_DIR/report.html, or comparison.html for several)")
    p.add_argument("--simulation", nargs="+", metavar="SIM_DIR", default=None,
                   help="add a simulation section from folders `design simulate` wrote")
    p.set_defaults(func=_cmd_report)

    p = sub.add_parser("dmo", help="design margin optimisation (Sec. 6.2.3): tighten the dmo: specs step "
                                   "by step to the Pareto-optimal design")
    p.add_argument("design", metavar="DESIGN.yaml", help="the design file, with a dmo: section")
    p.add_argument("--steps", type=int, default=None, metavar="N", help="most DMO steps (default dmo.steps or 30)")
    p.add_argument("--step", type=float, default=None, metavar="PERCENT",
                   help="boundary move per step, %% of the Level 2 width (default dmo.step_percent)")
    p.add_argument("--start", type=float, default=None, metavar="PERCENT",
                   help="margin of the first step, %% (negative loosens; default dmo.start_percent)")
    p.add_argument("--out", metavar="DIR", default=None, help="output folder (default reports/<name>_dmo/)")
    p.add_argument("--workers", type=int, default=None, metavar="K",
                   help="run each step in a local worker process (steps stay sequential)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None, help="run the steps on a Dask scheduler")
    p.add_argument("--resume", action="store_true", help="continue the DMO in --out from its last step")
    p.add_argument("--quiet", action="store_true", help="no progress display or summary")
    p.add_argument("--no-report", action="store_true", help="do not render report.html")
    p.set_defaults(func=_cmd_dmo)

    p = sub.add_parser("sweep", help="optimise independent variants of a design (parameter grid)")
    p.add_argument("design", metavar="DESIGN.yaml", help="the base design file")
    p.add_argument("--param", action="append", required=True, metavar="PATH=v1,v2,...",
                   help="design-file field and its values (repeat for a grid)")
    p.add_argument("--out", metavar="DIR", default=None, help="output folder (default reports/<name>_sweep/)")
    p.add_argument("--workers", type=int, default=None, metavar="K", help="local worker processes (default: CPUs)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None, help="Dask scheduler address (tcp://...)")
    p.add_argument("--quiet", action="store_true", help="no progress display or summary")
    p.set_defaults(func=_cmd_sweep)

    p = sub.add_parser("trim", help="trim the nonlinear aircraft model")
    p.add_argument("model", metavar="MODEL.yaml", help="the aircraft model file")
    _condition_args(p)
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_trim)

    p = sub.add_parser("linearize", help="trim and linearize the aircraft model into a LinearModel .npz")
    p.add_argument("model", metavar="MODEL.yaml", help="the aircraft model file")
    _condition_args(p)
    p.add_argument("--out", metavar="FILE.npz", required=True, help="the LinearModel file to write")
    p.add_argument("--reduce", nargs="*", default=None, metavar="GROUP",
                   help="state groups to reduce quasi-statically")
    p.set_defaults(func=_cmd_linearize)

    p = sub.add_parser("modes", help="in-vacuo beam modes and coupled structural modes of an aircraft")
    p.add_argument("model", metavar="MODEL.yaml", help="the aircraft model file")
    p.add_argument("--speed", type=float, default=0.0, metavar="KT",
                   help="airspeed of the trim the coupled modes are taken at, kt (default 0: hover)")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_modes)

    p = sub.add_parser("rotor", help="trim an isolated rotor")
    p.add_argument("rotor", metavar="ROTOR.yaml", help="the rotor data file")
    group = p.add_mutually_exclusive_group()
    group.add_argument("--thrust", type=float, default=None, metavar="LB",
                       help="trim the collective to this thrust, lb")
    group.add_argument("--collective", type=float, default=None, metavar="DEG",
                       help="fix the collective pitch, deg (default 8 when no --thrust)")
    p.add_argument("--mu", type=float, default=0.0, help="advance ratio")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.set_defaults(func=_cmd_rotor)

    p = sub.add_parser("specs", help="list the spec library, or one spec's parameters, defaults and "
                                     "Level boundaries with their provenance")
    p.add_argument("name", nargs="?", default=None, metavar="NAME",
                   help="a spec's CONDUIT name (e.g. StbMgG1); omit to list every spec")
    p.add_argument("--format", choices=("table", "json"), default="table", help="output format")
    p.add_argument("--set", default=None, metavar="FILE",
                   help="instead: check a spec-set file (or a design file's specs: section) and list "
                        "its specs, one line each")
    p.add_argument("--axes", default=None, metavar="A,B",
                   help="with --set: the design axes (comma-separated) the set is filtered to")
    p.set_defaults(func=_cmd_specs)
    return parser


def _positive_int(text: str) -> int:
    """An argparse type: a whole number >= 1 (argparse prints the message and exits 2)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {value}")
    return value


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``design`` console script.

    Returns
    -------
    int
        0 on success, 2 on an error the user can fix (printed as one line).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    np.set_printoptions(precision=5, suppress=True)
    with warnings.catch_warnings():
        library_show = warnings.showwarning

        def show(message, category, filename, lineno, file=None, line=None):
            if issubclass(category, WorkbenchWarning):  # one line, like an error, and go on
                print(f"design: warning: {message}", file=sys.stderr)
            else:
                library_show(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        warnings.simplefilter("always", WorkbenchWarning)
        try:
            return int(args.func(args) or 0)
        except WorkbenchError as exc:
            print(f"design: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("design: interrupted", file=sys.stderr)
            return 130

