"""Benchmark: time and size of one design's HTML report (target: under 2 s), side by side with a
baseline revision in one run, and whether the page's figures look the same.

Run on demand: ``OPENBLAS_NUM_THREADS=1 python -m tests.benchmarks.bench_report [RESULT_DIR ...]
[--baseline REV] [--rounds N] [--repeat N] [--profile]``. Without a result directory it first
runs ``design run designs/lctr_hover_latdir.yaml`` into a temporary one (``design run
designs/lctr_acah_full.yaml``, the full-order design, takes one to two minutes: pass its result
directory instead).

Measured per result directory, in a process that has collected it once (as at the end of
``design run``: imports and plant cache warm), best of ``--repeat``:

- ``write_report`` end to end (collect, draw and encode the figures, the page, the atomic
  write) with the default worker processes (one per idle CPU), with none (``workers=0``) and
  with one per further CPU, and its phases: ``collect`` (responses, key figures and specs at the
  result's gains) and ``render`` (figures and page, in this process; wall and CPU time);
- ``design report RESULT_DIR`` in a fresh interpreter (imports, plant cache read, everything);
- with ``--profile`` the shares of the serial render under cProfile: building the figures'
  artists, matplotlib's draw and encode (``savefig``: layout, ticks, text, paths to SVG), the
  rest (page template).

``--baseline REV`` (default ``0880a75``, the code before these changes) extracts ``workbench/``,
``specs/``, ``designs/``, ``models/`` of that revision with ``git archive`` into a temporary
folder (with this checkout's ``reports/.cache``); the baseline and this checkout are measured in
subprocesses, alternately for ``--rounds`` rounds (a change of machine load then hits both), and
the best of each is printed with their ratio. The look check compares every figure of the pages
``design report`` wrote in a fresh process (the ``<figure>`` elements; and the page but for its
footer's timing): byte-identical SVG is pixel-identical; figures that differ are rasterised with
cairosvg where installed and their worst pixel difference printed. ``--baseline none`` skips it.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
REPO = HERE.parents[2]
ROOT = Path(os.environ.get("BENCH_REPORT_ROOT", REPO))
DEFAULT_BASELINE = "0880a75"
#: Workers of the explicitly parallel measurement: one per further CPU.
WORKERS = max(1, (os.cpu_count() or 2) - 1)


def best(fn, repeat):
    """Best wall time (s) of ``fn()`` over ``repeat`` calls, and the last return value."""
    t_best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        t_best = min(t_best, time.perf_counter() - t)
    return t_best, out


def best_cpu(fn, repeat):
    """Best CPU time (s) of this process for ``fn()`` over ``repeat`` calls (steadier than the
    wall clock on a machine shared with other jobs)."""
    t_best, out = float("inf"), None
    for _ in range(repeat):
        t = time.process_time()
        out = fn()
        t_best = min(t_best, time.process_time() - t)
    return t_best, out


def render_shares(view_fn, render_fn) -> dict:
    """Shares of one serial render under cProfile: artists built, savefig, the rest."""
    import cProfile
    import pstats

    view = view_fn()
    prof = cProfile.Profile()
    prof.enable()
    render_fn(view)
    prof.disable()
    stats = pstats.Stats(prof).stats
    total = sum(v[2] for v in stats.values())     # own time of every function
    cum = {}
    for (file, _, name), v in stats.items():
        if name in ("savefig", "run_job", "render") and ("figure.py" in file or "report" in file):
            cum[name] = max(cum.get(name, 0.0), v[3])
    render = cum.get("render", total)
    savefig = cum.get("savefig", 0.0)
    return {"savefig": savefig / render, "build": max(cum.get("run_job", render) - savefig, 0.0) / render}


def measure(result: Path, repeat: int, profile: bool, out_dir: Path) -> dict:
    """Timings of one result directory's report with the code on the path (this tree or the
    baseline's)."""
    import inspect

    import workbench
    from workbench.report import data, html

    parallel = "workers" in inspect.signature(html.write_report).parameters
    data.collect(result)                                    # warm: imports, plant cache
    out = {"module": workbench.__file__, "parallel": parallel}
    out["collect"], view = best(lambda: data.collect(result), repeat)
    out["render"], page = best(lambda: html.render([view]), repeat)
    out["render_cpu"], _ = best_cpu(lambda: html.render([view]), repeat)
    out["figures"] = page.count('<figure class="plot"')
    out["png"] = page.count("data:image/png")
    page_file = out_dir / "report.html"
    out["end_to_end"], _ = best(lambda: html.write_report([result], page_file), repeat)
    if parallel:
        from workbench.report.figure_jobs import default_workers

        out["default_workers"] = default_workers()
        out["end_to_end_serial"], _ = best(lambda: html.write_report([result], page_file, workers=0), repeat)
        out["end_to_end_parallel"], _ = best(lambda: html.write_report([result], page_file, workers=WORKERS), repeat)
    else:
        out["end_to_end_serial"] = out["end_to_end_parallel"] = out["end_to_end"]
    out["bytes"] = page_file.stat().st_size
    # the page compared is the fresh process's (SVG ids are salted by figure count per process
    # at the baseline, per page now)
    cli_out = out_dir / "cli.html"
    out["page"] = str(cli_out)
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "workbench.cli", "report", str(result), "--out", str(cli_out)],
                   check=True, capture_output=True, cwd=ROOT)
    out["cli"] = time.perf_counter() - t
    if profile:
        out["shares"] = render_shares(lambda: data.collect(result), lambda v: html.render([v]))
    return out


def figures(page: str) -> list[str]:
    """The page's ``<figure>`` elements, each with its ids renamed in order of appearance (the
    ids are salted per figure, by a per-process count at the baseline, so they differ between
    runs without changing what is drawn)."""
    out = []
    for fig in re.findall(r'<figure class="plot".*?</figure>', page, flags=re.S):
        names: dict[str, str] = {}
        for name in re.findall(r'\bid="([^"]+)"', fig):
            names.setdefault(name, f"id{len(names)}")
        ref = re.compile(r'(\bid="|href="#|url\(#)([^")]+)')
        out.append(ref.sub(lambda m: m.group(1) + names.get(m.group(2), m.group(2)), fig))
    return out


def look(page_a: str, page_b: str) -> str:
    """How the figures of two pages compare (see module docstring)."""
    a, b = figures(page_a), figures(page_b)
    if len(a) != len(b):
        return f"{len(a)} figures against {len(b)}: the pages differ"
    differ = [i for i, (x, y) in enumerate(zip(a, b)) if x != y]
    footer = re.compile(r"in [0-9.]+ s\.</p>")
    same_page = footer.sub("", page_a) == footer.sub("", page_b)
    if not differ:
        return (f"all {len(a)} figures identical, SVG text but for its ids (worst pixel difference 0)"
                + ("; the whole page identical but for its timing" if same_page else ""))
    try:
        import io

        import cairosvg
        import numpy as np
        from PIL import Image
    except ImportError:
        return f"{len(differ)} of {len(a)} figures differ in their SVG text (install cairosvg for pixels): {differ[:10]}"
    worst = 0.0
    for i in differ:
        imgs = []
        for fig in (a[i], b[i]):
            svg = re.search(r"<svg.*?</svg>", fig, flags=re.S)
            png = cairosvg.svg2png(bytestring=svg.group(0).encode()) if svg else b""
            imgs.append(np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) if png else None)
        if imgs[0] is None or imgs[1] is None or imgs[0].shape != imgs[1].shape:
            worst = float("inf")
            continue
        worst = max(worst, float(np.abs(imgs[0] - imgs[1]).max()))
    return f"{len(differ)} of {len(a)} figures differ in their SVG text; worst pixel difference {worst:g} of 255"


def extract(rev: str, tmp: Path) -> Path:
    """The files of revision ``rev`` in ``tmp`` (with this checkout's plant cache)."""
    tmp.mkdir(parents=True)
    paths = ["workbench", "specs", "designs", "models"]
    archive = subprocess.run(["git", "-C", str(REPO), "archive", rev, *paths], check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(tmp)], input=archive, check=True)
    cache = REPO / "reports" / ".cache"
    if cache.is_dir():
        shutil.copytree(cache, tmp / "reports" / ".cache")
    return tmp


def run_tree(tree: Path, results: list[Path], repeat: int, profile: bool, pages: Path) -> list[dict]:
    """This script's measurement with the ``workbench`` of ``tree`` in a subprocess."""
    env = dict(os.environ, PYTHONPATH=f"{tree}{os.pathsep}{REPO}", BENCH_REPORT_ROOT=str(tree))
    args = [sys.executable, "-m", "tests.benchmarks.bench_report", "--json", str(pages),
            "--repeat", str(repeat), *(["--profile"] if profile else []), *map(str, results)]
    proc = subprocess.run(args, env=env, capture_output=True, text=True, cwd=tree)
    if proc.returncode:
        raise SystemExit(f"measurement with {tree} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def merged(runs: list[list[dict]]) -> list[dict]:
    """Per result directory, the best (smallest) of every timing over the rounds."""
    out = []
    for per_round in zip(*runs):
        best_of = dict(per_round[0])
        for r in per_round[1:]:
            for k, v in r.items():
                if isinstance(v, float) and k != "bytes":
                    best_of[k] = min(best_of[k], v)
        out.append(best_of)
    return out


def show(name: str, cur: dict, base: dict | None, rev: str) -> None:
    print(f"\n{name}: {cur['figures']} figures ({cur['png']} as PNG), {cur['bytes'] / 1e6:.2f} MB")
    rows = [(f"write_report, default ({cur.get('default_workers', 0)} workers)", "end_to_end"),
            ("  the same, no workers", "end_to_end_serial"), (f"  the same, {WORKERS} worker(s)", "end_to_end_parallel"),
            ("  collect", "collect"), ("  render (serial)", "render"), ("  render (serial), CPU time", "render_cpu"),
            ("design report (fresh process)", "cli")]
    for text, key in rows:
        line = f"  {text:33s} {cur[key]:6.2f} s"
        if base is not None:
            line += f"   (at {rev}: {base[key]:6.2f} s, ratio {base[key] / cur[key]:4.2f} x)"
        print(line)
    fastest = min(cur["end_to_end"], cur["end_to_end_serial"], cur["end_to_end_parallel"])
    print(f"  target < 2 s for write_report end to end: {'met' if fastest < 2.0 else 'NOT met'} "
          f"(fastest {fastest:.2f} s; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs)")
    if "shares" in cur:
        s = cur["shares"]
        print(f"  serial render under cProfile: {100 * s['build']:.0f} % building artists, "
              f"{100 * s['savefig']:.0f} % matplotlib draw + SVG encode (savefig), "
              f"{100 * (1 - s['build'] - s['savefig']):.0f} % page and the rest")
    if base is not None:
        print("  look: " + look(Path(base["page"]).read_text(encoding="utf-8"),
                                Path(cur["page"]).read_text(encoding="utf-8")))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("results", nargs="*", type=Path, help="result directories (default: run the lat/dir design)")
    parser.add_argument("--repeat", type=int, default=2, help="repeats per round")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds of baseline and current")
    parser.add_argument("--baseline", default=DEFAULT_BASELINE, help="git revision to time side by side ('none': skip)")
    parser.add_argument("--profile", action="store_true", help="also print the shares of the render under cProfile")
    parser.add_argument("--json", metavar="DIR", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    work = args.json or Path(tempfile.mkdtemp(prefix="bench_report_"))
    work.mkdir(parents=True, exist_ok=True)
    try:
        results = [r.resolve() for r in args.results]
        if not results:
            from workbench.cli import main as cli

            results = [work / "lctr_hover_latdir"]
            t = time.perf_counter()
            cli(["run", str(REPO / "designs" / "lctr_hover_latdir.yaml"), "--out", str(results[0]), "--quiet"])
            print(f"design run (optimisation + report): {time.perf_counter() - t:.2f} s")
        if args.json:
            out = []
            for k, r in enumerate(results):
                (work / str(k)).mkdir()
                out.append(measure(r, args.repeat, args.profile, work / str(k)))
            print(json.dumps(out))
            return 0
        rev = None if args.baseline in ("", "none") else args.baseline
        tree = extract(rev, work / "baseline") if rev else None
        base_runs, cur_runs = [], []
        for k in range(args.rounds):        # interleaved, so a change of machine load hits both
            if tree is not None:
                base_runs.append(run_tree(tree, results, args.repeat, args.profile, work / f"base{k}"))
            cur_runs.append(run_tree(REPO, results, args.repeat, args.profile, work / f"cur{k}"))
        base = merged(base_runs) if base_runs else None
        if base is not None:
            print(f"baseline {rev}: workbench imported from {base[0]['module']}")
        print(f"best of {args.rounds} interleaved rounds of {args.repeat} repeats")
        for k, r in enumerate(results):
            show(r.name, merged(cur_runs)[k], None if base is None else base[k], rev)
    finally:
        if not args.json:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
