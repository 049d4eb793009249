"""The ``nsos`` command line: simulate, spacetime, bench, estimate, calibrate, compare, followup, cluster, outflow,
render."""

from __future__ import annotations

import argparse
import os
import re
import sys

from .point import paths
from .runs.detection import MINUTE
from .point.params import EXTENSIONS, FIELD_FLAGS, FIELD_HELP, ParameterError, Params
from .point.readings import DEFAULT, READINGS
from .point.variants import DEFAULT_MODEL, MODELS


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad argument in one line and exits 2 (no usage dump, no traceback)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def parse_seeds(text: str) -> list[int]:
    """'7', '0-9', '0-4,10,12-13' -> list of seeds (each >= 0, ranges inclusive)."""
    seeds: list[int] = []
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or (m.group(2) is not None and int(m.group(2)) < int(m.group(1))):
            raise ParameterError(f"seeds={text!r} is invalid: expected N, N-M (N <= M) or a comma list of these, "
                                 "with integers >= 0")
        a = int(m.group(1))
        b = int(m.group(2)) if m.group(2) is not None else a
        seeds.extend(range(a, b + 1))
    if len(set(seeds)) != len(seeds):
        raise ParameterError(f"seeds={text!r} is invalid: a seed is listed twice")
    return seeds


def parse_rhos(text: str) -> list[float]:
    """'0.3', '0.1,0.2', 'start:stop:step' (stop included when it lies on the grid), or a comma list
    of these: the densities of ``nsos.point.grids.expand_grid``, sorted, each once."""
    from .point.grids import expand_grid

    try:
        return expand_grid([t if ":" in t else float(t) for t in text.split(",")])
    except ValueError:
        raise ParameterError(f"rho={text!r} is invalid: expected a number, start:stop:step with step > 0 and "
                             "stop >= start, or a comma list of these") from None


def parse_sites(text: str) -> list[int]:
    """'0,250,500' -> detector sites (checked against the road by nsos.runs.detection.check_detectors)."""
    try:
        return [int(t) for t in text.split(",")]
    except ValueError:
        raise ParameterError(f"detectors={text!r} is invalid: expected a comma list of integer cells") from None


def _detector_args(a) -> list[int] | None:
    """--detectors/--interval/--series-out: all or none; the sites, or None without detectors."""
    if a.detectors is None:
        for name, val in (("interval", a.interval), ("series_out", a.series_out)):
            if val is not None:
                raise ParameterError(f"--{name.replace('_', '-')} {val} needs --detectors")
        return None
    if a.series_out is None:
        raise ParameterError("--detectors needs --series-out: the file for the per-interval series")
    if a.model != DEFAULT_MODEL:
        raise ParameterError(f"--detectors does not apply to --model {a.model} (detectors: NS and NSOS, ring and open road)")
    if a.interval is None:
        a.interval = MINUTE
    return parse_sites(a.detectors)


def _write_series(frames, out: str) -> None:
    import pandas as pd

    from .point.io import write_csv

    df = pd.concat(frames, ignore_index=True)
    write_csv(df, out)
    print(f"nsos: wrote {len(df)} detector rows to {out}", file=sys.stderr)


def progress(iterable, desc: str, total: int | None = None):
    """A progress bar on stderr (tqdm) when stderr is a terminal and the work lasts over
    NSOS_PROGRESS_DELAY seconds (default 2); the plain iterable otherwise.  It only watches:
    results are the same either way."""
    from tqdm import tqdm

    delay = float(os.environ.get("NSOS_PROGRESS_DELAY", "2"))
    return tqdm(iterable, desc=desc, total=total, disable=not sys.stderr.isatty(), delay=delay, leave=False,
                file=sys.stderr)


#: the point flags of ``nsos spacetime`` (a small ring from a random start, no detectors or model choice)
SPACETIME_FIELDS = ("L", "rho", "vmax", "p", "q", "steps", "rule", *EXTENSIONS)


def _add_point_args(p, defaults, names=tuple(FIELD_FLAGS)):
    """The flags of a point's fields ``names`` (nsos.point.params.FIELD_FLAGS: type, default, choices;
    FIELD_HELP: what each means); ``defaults`` overrides the defaults of this command."""
    for name in names:
        typ, default, choices = FIELD_FLAGS[name]
        p.add_argument(f"--{name}", type=typ, default=defaults.get(name, default), help=FIELD_HELP[name],
                       **({"choices": list(choices)} if choices else {}))


def _extensions(a) -> dict:
    """The extension parameters given on the command line, by name (nsos.point.params.EXTENSIONS)."""
    return {name: getattr(a, name) for name in EXTENSIONS if getattr(a, name, None) is not None}


def _write_rows(df, out: str) -> int:
    """``nsos simulate``'s table to ``out`` (atomically) or, for '-', to stdout."""
    from .point.io import write_csv

    if out == "-":
        df.to_csv(sys.stdout, index=False)
    else:
        write_csv(df, out)
        print(f"nsos: wrote {len(df)} rows to {out}", file=sys.stderr)
    return 0


def _cmd_simulate_open(a) -> int:
    import pandas as pd

    from .runs.detection import check_detectors
    from .runs.openroad import OPEN_COLUMNS, open_point, simulate_open

    if a.rho is not None:
        raise ParameterError(f"--rho {a.rho} does not apply to --boundary open: the road starts empty and its "
                             "density follows from --alpha and --beta")
    if a.model != DEFAULT_MODEL:
        raise ParameterError(f"--model {a.model} does not apply to --boundary open (the open road runs NS and NSOS)")
    for name in ("alpha", "beta"):
        if getattr(a, name) is None:
            raise ParameterError(f"--{name} is missing: --boundary open needs --alpha and --beta")
    seeds = parse_seeds(a.seeds)
    discard = a.steps // 2 if a.discard is None else a.discard
    rule = a.rule or DEFAULT
    sites = _detector_args(a)
    ext = _extensions(a)
    P = open_point(a.L, a.vmax, a.p, a.q, a.alpha, a.beta, a.steps, discard, rule, **ext)
    for s in seeds:  # every seed is checked before anything runs or is written
        P.stream(s)
    if sites is not None:
        check_detectors(sites, a.interval, a.L, a.steps - discard, boundary="open")
    rows, series = [], []
    with progress(seeds, "nsos simulate: seeds") as it:
        for s in it:
            r = simulate_open(P, s, **({"sites": sites, "interval": a.interval} if sites is not None else {}))
            rows.append(r.row())
            if sites is not None:
                series.append(r.detectors.frame())
    df = pd.DataFrame(rows)[OPEN_COLUMNS + [c for c in rows[0] if c not in OPEN_COLUMNS]]
    if sites is not None:
        _write_series(series, a.series_out)
    return _write_rows(df, a.out)


def _cmd_simulate(a) -> int:
    from .runs.simulation import curve_frame, table_columns

    if a.boundary == "open":
        return _cmd_simulate_open(a)
    for name in ("alpha", "beta"):
        if getattr(a, name) is not None:
            raise ParameterError(f"--{name} {getattr(a, name)} applies only to --boundary open")
    a.rho = "0.3" if a.rho is None else a.rho

    if a.rule is not None and not MODELS[a.model].readings:
        raise ParameterError(f"--rule {a.rule} does not apply to --model {a.model}: rule 2(II) is the one-lane "
                             "overtaking rule")
    rhos = parse_rhos(a.rho)
    seeds = parse_seeds(a.seeds)
    discard = a.steps // 2 if a.discard is None else a.discard
    rule = a.rule or DEFAULT
    sites = _detector_args(a)
    ext = _extensions(a)
    # every density is checked before anything runs or is written
    points = [Params(a.L, r, a.vmax, a.p, a.q, a.steps, discard, rule=rule, model=a.model, **ext) for r in rhos]
    columns = table_columns(a.model, extra=a.extra) + list(points[0].extensions())
    if sites is not None:
        return _simulate_detectors(a, points, seeds, sites, columns)
    with progress(None, "nsos simulate: densities", total=len(rhos)) as bar:
        df = curve_frame(points[0], seeds, rhos=rhos, threads=a.threads, progress=lambda *_: bar.update())
    return _write_rows(df[columns], a.out)


def _simulate_detectors(a, points, seeds, sites, columns) -> int:
    """The ring with detectors: one run per (rho, seed) (nsos.runs.detectors); the same rows as without."""
    import pandas as pd

    from .runs.detection import SERIES_COLUMNS, check_detectors
    from .runs.detectors import detect
    check_detectors(sites, a.interval, a.L, points[0].T)
    rows, series = [], []
    with progress(None, "nsos simulate: runs", total=len(points) * len(seeds)) as bar:
        for P in points:
            for s in seeds:
                res, ser = detect(P, s, sites, a.interval)
                rows.append(res.row())
                series.append(ser.frame().assign(rho=P.rho)[["rho", *SERIES_COLUMNS]])
                bar.update()
    df = pd.DataFrame(rows)[columns]
    _write_series(series, a.series_out)
    return _write_rows(df, a.out)


def _cmd_spacetime(a) -> int:
    from .runs.simulation import record
    from .runs.spacetime import render

    rhos = parse_rhos(a.rho)
    if len(rhos) != 1:
        raise ParameterError(f"rho={a.rho!r} is invalid: spacetime takes a single density")
    if a.discard < 0:
        raise ParameterError(f"discard={a.discard!r} is invalid: discard must be an integer >= 0")
    if a.seed < 0:
        raise ParameterError(f"seed={a.seed!r} is invalid: seeds must be integers >= 0")
    P = Params(a.L, rhos[0], a.vmax, a.p, a.q, a.steps + a.discard, 0, rule=a.rule or DEFAULT, **_extensions(a))
    rec = record(P, a.seed)
    print(render(rec, first=a.discard + 1 if a.discard else 0))
    return 0


def _cmd_bench(a) -> int:
    from .planning import bench

    return bench.main(quick=a.quick, reference=not a.no_reference, cpu=a.cpu)


def _cmd_estimate(a) -> int:
    from .pipeline import estimate

    return estimate.main(a.configfile, a.ns_per_update, a.cores, progress=progress, plan_cores=a.plan_cores,
                         base=a.base)


def _cmd_calibrate(a) -> int:
    from .planning import costmodel
    from .pipeline import estimate

    c = estimate.calibrate(a.configfile, a.benchmarks, base=a.base, write=not a.dry_run, source=a.source)
    print(f"ns per vehicle-update {c['ns_per_update']}, g(r) factor {c['g_cost_factor']}, job start-up "
          f"{c['job_overhead_s']} s, post-processing {c['post_work_s']} s (chain {c['post_chain_s']} s), compile "
          f"{c['compile_s']} s; {c['source']}")
    print(("not written (--dry-run)" if a.dry_run else f"written to {costmodel.CONSTANTS_FILE}"), file=sys.stderr)
    return 0


def _cmd_compare(a) -> int:
    from .point.provenance import CLOSE_RTOL, compare_published, compare_trees

    for d in (a.a, a.b):
        if not os.path.isdir(d):
            raise ParameterError(f"folder={d!r} is invalid: not a directory")
    if a.published:
        from .studies import STUDIES

        r = compare_published(a.b, a.a, tuple(STUDIES))
    else:
        r = compare_trees(a.a, a.b)
    for f, d in r["close"]:
        print(f"close: {f} (numbers within {d:.1e} relative)")
    for kind in ("differ", "only_a", "only_b"):
        for f in r[kind]:
            print(f"{kind}: {f}")
    print(f"{len(r['same'])} files identical apart from provenance, {len(r['close'])} tables equal to "
          f"{CLOSE_RTOL:g} relative, {len(r['differ'])} differ, {len(r['only_a'])} only in {a.a}, "
          f"{len(r['only_b'])} only in {a.b}")
    return 0 if not (r["differ"] or r["only_a"] or r["only_b"]) else 1


def _cmd_publish(a) -> int:
    """A study's published copy: its report's files and its figures' PNGs under docs/<study>/, every
    source checked before anything is copied."""
    import shutil
    from pathlib import Path

    from .studies import STUDIES

    if a.study not in STUDIES:
        raise ParameterError(f"study={a.study!r} is invalid: one of {', '.join(STUDIES)}")
    S = STUDIES[a.study]
    files = [Path(paths.study_file(S.name, f)) for f in S.report_files]
    files += [Path(paths.study_figure(S.name, n, "png")) for n in S.figures]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise ParameterError(f"study={a.study!r}: its run is incomplete, missing {', '.join(missing)} "
                             f"(run snakemake -j2 {a.study})")
    out = Path(paths.study_docs(S.name))
    out.mkdir(parents=True, exist_ok=True)
    for f in files:
        shutil.copyfile(f, out / f.name)
    print(f"nsos publish: copied {len(files)} files to {out}", file=sys.stderr)
    return 0


def _cmd_followup(a) -> int:
    """The follow-up study without Snakemake: its parts' tables, then its report and figures."""
    from pathlib import Path

    from .point import config as nsconfig
    from .studies.followup import plots, render, study
    from .point.io import write_csv

    cfg = nsconfig.load(a.configfile, a.base)
    fc = cfg["followup"]
    study.check(fc)
    parts = list(study.PARTS) if a.part is None else [a.part]
    out = Path(a.out)
    for part in parts:
        for name, df in study.run(fc, part).items():
            write_csv(df, out / f"{name}.csv")
            print(f"nsos followup: wrote {out / f'{name}.csv'}", file=sys.stderr)
    if a.part is not None:
        return 0
    import pandas as pd

    tables = {n: pd.read_csv(out / f"{n}.csv") for ts in study.PARTS.values() for n in ts}
    doc = render.write_report(tables, fc, None, out / "followup.md", out / "followup.json")
    print(f"nsos followup: wrote {out / 'followup.md'} and {out / 'followup.json'}", file=sys.stderr)
    for name in plots.NAMES:
        pdf, png = (Path(a.figures) / f"{name}.{ext}" for ext in ("pdf", "png"))
        render.write_figure(name, tables, doc, fc, None, pdf, png)
        print(f"nsos followup: wrote {png}", file=sys.stderr)
    return 0


def _cmd_render(a) -> int:
    from .pipeline.render import from_tables

    numbers = None if a.figure is None else [a.figure]
    try:
        files = from_tables(a.source, a.figures, a.report, numbers, log=lambda m: print(m, file=sys.stderr))
    except FileNotFoundError as e:
        raise ParameterError(f"source={a.source!r} is invalid: {e.strerror}: {e.filename}") from None
    print(f"nsos: wrote {len(files)} files from the tables in {a.source}", file=sys.stderr)
    return 0


def _cmd_cluster(a) -> int:
    import pandas as pd

    from .studies.theory import cluster_flow
    from .studies.theory.cluster import check_cluster
    from .studies.theory.overtaking import check_nsos

    rhos = parse_rhos(a.rho)
    try:
        ns = [int(t) for t in a.n.split(",")]
    except ValueError:
        raise ParameterError(f"n={a.n!r} is invalid: expected a comma list of integers >= 1") from None
    points = [(n, r) for n in ns for r in rhos]
    rule = a.rule or DEFAULT
    for n, r in points:  # every point is checked before anything is computed or written
        check_cluster(r, a.vmax, a.p, n)
        if a.q != 0:
            check_nsos(a.q, rule, 2 * a.vmax if a.reach is None else a.reach, n, a.vmax)
    rows = []
    with progress(points, "nsos cluster: densities") as it:
        for n, r in it:
            st = cluster_flow(r, a.vmax, a.p, n, q=a.q, rule=rule, reach=a.reach, tol=a.tol, max_iter=a.max_iter)
            rows.append({"rho": r, "vmax": a.vmax, "p": a.p, "q": a.q, "rule": rule, "n": n, "flow": st.flow,
                         "iterations": st.iterations, "error": st.error, "converged": st.converged})
    return _write_rows(pd.DataFrame(rows), a.out)


def _floats(name: str, text: str) -> list[float]:
    try:
        return [float(t) for t in text.split(",")]
    except ValueError:
        raise ParameterError(f"{name}={text!r} is invalid: expected a number or a comma list of numbers") from None


def _cmd_outflow(a) -> int:
    from .runs.outflow import outflow_frame

    rules = list(READINGS) if a.rule == "all" else a.rule.split(",")
    points = [{"N": a.N, "vmax": a.vmax, "p": a.p, "q": q, "p0": p0}
              for p0 in (_floats("p0", a.p0) if a.p0 is not None else [None]) for q in _floats("q", a.q)]
    df = outflow_frame(points, parse_seeds(a.seeds), rules=rules, detector=a.detector, skip=a.skip, steps=a.steps,
                       threads=a.threads, log=lambda m: print(f"nsos outflow: {m}", file=sys.stderr, flush=True))
    return _write_rows(df, a.out)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    ap = _Parser(prog="nsos", description="NS / NSOS traffic cellular automata (Su et al., EPJ B 89, 2016)")
    ap.add_argument("--version", action="version", version=f"nsos {__version__}")
    sub = ap.add_subparsers(dest="cmd", required=True, parser_class=_Parser)

    s = sub.add_parser("simulate", help="run seeds of a parameter point (or a rho sweep); one CSV row per (rho, seed)")
    _add_point_args(s, {})
    s.add_argument("--seeds", type=str, default="0-9", help="seeds: N, N-M or a comma list (default 0-9)")
    s.add_argument("--out", type=str, required=True, help="CSV file to write, '-' for stdout")
    s.add_argument("--threads", type=int, default=None, help="threads (default: all cores)")
    s.add_argument("--extra", action="store_true", help="also write transient_velocity_sum, draws, successes")
    s.add_argument("--detectors", default=None,
                   help="loop detectors at these cells (a comma list; the open road: 1 .. L-1): their per-interval "
                        "flow, speed, occupancy and local density go to --series-out (docs/model.md, \"Detectors\"); "
                        "the main table is unchanged")
    s.add_argument("--interval", type=int, default=None,
                   help=f"detector aggregation interval in steps (default {MINUTE}: one minute at 1 step = 1 s)")
    s.add_argument("--series-out", default=None, help="CSV file for the detector series (with --detectors)")
    s.set_defaults(func=_cmd_simulate)

    t = sub.add_parser("spacetime", help="print the Fig. 2 space-time diagram of a small ring")
    _add_point_args(t, {"L": 30, "rho": "0.5", "steps": 30}, SPACETIME_FIELDS)
    t.add_argument("--seed", type=int, default=1)
    t.add_argument("--discard", type=int, default=0, help="steps run before the rows shown")
    t.set_defaults(func=_cmd_spacetime)

    b = sub.add_parser("bench", help="print ns per vehicle-update of the kernels (medians)")
    b.add_argument("--quick", action="store_true", help="fewer steps and repeats (a smoke run)")
    b.add_argument("--no-reference", action="store_true", help="skip the slow reference kernel")
    b.add_argument("--cpu", type=int, default=None, help="pin the bench to this CPU (default: let the OS choose)")
    b.set_defaults(func=_cmd_bench)

    e = sub.add_parser("estimate", help="jobs, vehicle-updates and predicted wall time of a workflow config")
    e.add_argument("--configfile", default="config.yaml",
                   help="the workflow config; merged into --base as snakemake's --configfile merges it")
    e.add_argument("--base", default=None,
                   help="the Snakefile's own configfile (default: ./config.yaml where it exists; '' for none)")
    e.add_argument("--ns-per-update", type=float, default=None,
                   help="kernel cost to predict with (default: measure it now)")
    e.add_argument("--cores", type=int, default=2, help="cores to predict the wall time on (default 2)")
    e.add_argument("--plan-cores", type=int, default=None,
                   help="the job layout's plan_cores (default: --cores, as --config plan_cores=K gives the workflow)")
    e.set_defaults(func=_cmd_estimate)

    c = sub.add_parser("calibrate", help="fit the cost model (src/nsos/planning/costmodel.json) to a run's benchmark records")
    c.add_argument("--configfile", default="config.yaml", help="the config of the run (merged into config.yaml)")
    c.add_argument("--base", default=None, help=argparse.SUPPRESS)
    c.add_argument("--benchmarks", default=f"{paths.RESULTS}/benchmarks", help="the run's benchmark folder")
    c.add_argument("--dry-run", action="store_true", help="print the constants, do not write them")
    c.add_argument("--source", default="", help="the run the records come from, recorded in costmodel.json")
    c.set_defaults(func=_cmd_calibrate)

    k = sub.add_parser("compare", help="are two runs' outputs (results/, paper_figures/) identical apart from provenance?")
    k.add_argument("a", help="the first run's folder (a checkout or a copy); with --published the checkout whose "
                             "docs/ is compared")
    k.add_argument("b", help="the second run's folder")
    k.add_argument("--published", action="store_true",
                   help="compare a's published docs/ (figures, tables, report, claims, variants) with b's run")
    k.set_defaults(func=_cmd_compare)

    u = sub.add_parser("publish", help="copy a study's report files and figures (PNG) from its run to docs/<study>/")
    u.add_argument("study", help="a study of nsos.studies (followup, vdr, theory, ...)")
    u.set_defaults(func=_cmd_publish)

    f = sub.add_parser("followup", help="the follow-up study (synchronized flow, the open road) without Snakemake")
    f.add_argument("--configfile", default="config.yaml", help="the config whose followup section is run")
    f.add_argument("--base", default=None, help=argparse.SUPPRESS)
    f.add_argument("--part", default=None, choices=("calibration", "ring", "open", "phase"),
                   help="only this part's tables (default: every part, then the report and figures)")
    f.add_argument("--out", default=paths.study_dir("followup"), help="folder for the tables, followup.md and followup.json")
    f.add_argument("--figures", default=f"{paths.FIGURES}/followup", help="folder for the figures")
    f.set_defaults(func=_cmd_followup)

    t = sub.add_parser("cluster", help="the NS/NSOS fundamental diagram in the n-cluster approximation (docs/theory.md)")
    t.add_argument("--rho", type=str, default="0.05:0.95:0.05", help="densities in (0,1]: a number, a comma list or "
                   "start:stop:step (default 0.05:0.95:0.05)")
    t.add_argument("--vmax", type=int, default=5, help="maximum velocity (>= 1)")
    t.add_argument("--p", type=float, default=0.25, help="random braking probability in [0,1]")
    t.add_argument("--q", type=float, default=0.0, help="overtaking probability in [0,1] (default 0: the NS model; "
                   "q > 0: the NSOS map, n <= 2 at vmax = 5)")
    t.add_argument("--rule", default=None, choices=list(FIELD_FLAGS["rule"][2]), help=FIELD_HELP["rule"])
    t.add_argument("--reach", type=int, default=None, help="q > 0: cells the window reaches beyond the NS map's "
                   "(default 2 vmax; docs/theory.md)")
    t.add_argument("--n", type=str, default="1,2,3", help="cluster sizes, a comma list (default 1,2,3; n = 1: the "
                   "site-oriented mean field)")
    t.add_argument("--tol", type=float, default=1e-10, help="convergence: estimated distance of the cluster "
                   "probabilities from the fixed point (docs/theory.md)")
    t.add_argument("--max-iter", type=int, default=100_000, help="maps at most per density (then converged = False)")
    t.add_argument("--out", type=str, required=True, help="CSV file to write, '-' for stdout")
    t.set_defaults(func=_cmd_cluster)

    o = sub.add_parser("outflow", help="the outflow of a compact jam released into an empty road, by a detector "
                                       "downstream (docs/model.md, \"The outflow of a jam\"); one CSV row per point")
    o.add_argument("--N", type=int, default=400, help="vehicles in the jam (>= 2; default 400)")
    o.add_argument("--vmax", type=int, default=5, help="maximum velocity (>= 1)")
    o.add_argument("--p", type=float, default=0.25, help="random braking probability of a moving vehicle in [0,1]")
    o.add_argument("--p0", type=str, default=None, help="braking probability of a standing vehicle in [0,1], or a "
                   "comma list (default: p, the NS model)")
    o.add_argument("--q", type=str, default="0", help="overtaking probability in [0,1], or a comma list (default 0)")
    o.add_argument("--rule", type=str, default=DEFAULT, help="reading(s) of rule 2(II) at q > 0: a comma list of "
                   f"{', '.join(READINGS)}, or all (default {DEFAULT})")
    o.add_argument("--seeds", type=str, default="0-63", help="seeds: N, N-M or a comma list (default 0-63)")
    o.add_argument("--detector", type=int, default=100, help="cells between the jam's front vehicle and the "
                   "detector (>= 1; default 100)")
    o.add_argument("--skip", type=int, default=None, help="vehicles left out at each end of the jam (default "
                   "min(10, (N-2)//2))")
    o.add_argument("--steps", type=int, default=None, help="steps per run (default: long enough for every vehicle "
                   "to pass the detector)")
    o.add_argument("--threads", type=int, default=None, help="threads (default: all cores)")
    o.add_argument("--out", type=str, required=True, help="CSV file to write, '-' for stdout")
    o.set_defaults(func=_cmd_outflow)

    r = sub.add_parser("render", help="every figure and the report from published tables, without simulating")
    r.add_argument("--from", dest="source", default=paths.DOCS_RESULTS,
                   help="folder with tables/ (and its provenance.json) and analysis/ (default docs/results)")
    r.add_argument("--figures", default=paths.FIGURES, help="folder for the PDF/PNG files")
    r.add_argument("--report", default=paths.report(), help="where to write the report (claims.json beside it)")
    r.add_argument("--figure", type=int, default=None, help="only this figure number (no report)")
    r.set_defaults(func=_cmd_render)
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    a = ap.parse_args(argv)
    try:
        return a.func(a)
    except BrokenPipeError:  # the reader of --out - closed early (| head): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ParameterError, OSError, ValueError) as e:  # bad parameter, unwritable --out, unreadable config
        print(f"nsos: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
