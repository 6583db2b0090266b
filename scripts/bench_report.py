#!/usr/bin/env python3
"""bench/results.json and docs/performance.md from what scripts/bench.sh measured.

  bench_report.py --bench bench --build build --docs docs

Reads the Google Benchmark JSON of every tests/bench/ binary (bench/raw/),
and the pipelines' metrics.json and GNU time lines (bench/runs/). Writes
bench/results.json (machine, compiler, revision, every benchmark's median,
every pipeline's timing) and docs/performance.md with its plots in
docs/performance/: per-scan filter time against map size (EKF and CEKF, log
scale), per-stage time of the rawlog pipeline, real-time factors.
"""

import argparse
import datetime
import json
import pathlib
import re
import subprocess
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:  # the tables are written without it; `make bench` installs it
    plt = None

# The targets of the performance issue, checked against what was measured.
TARGETS = {
    "chain_rtf": 1000,    # the SLAM chain on the mock town drive (processing real-time factor)
    "process_rtf": 500,   # the whole slam_rawlog process on it
    "walls_us": 20,       # wall extraction per 181-beam scan
}

UNIT_TO_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def cpu_model():
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def compiler(build):
    for f in sorted(pathlib.Path(build, "CMakeFiles").glob("*/CMakeCXXCompiler.cmake")):
        text = f.read_text()
        ident = re.search(r'set\(CMAKE_CXX_COMPILER_ID "([^"]*)"\)', text)
        version = re.search(r'set\(CMAKE_CXX_COMPILER_VERSION "([^"]*)"\)', text)
        if ident and version:
            return f"{ident.group(1)} {version.group(1)}"
    return "unknown"


def build_type(build):
    cache = pathlib.Path(build, "CMakeCache.txt")
    if cache.exists():
        m = re.search(r"^CMAKE_BUILD_TYPE:STRING=(.*)$", cache.read_text(), re.M)
        if m:
            return m.group(1)
    return "unknown"


def revision():
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True)
        # The report's own outputs from an earlier run do not make the tree
        # measured another one.
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                                ":(exclude)bench/results.json", ":(exclude)docs/performance.md",
                                ":(exclude)docs/performance"], capture_output=True, text=True, check=True).stdout.strip()
        return out.stdout.strip() + ("+changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def benchmarks(raw):
    """Median of the repetitions of every benchmark, in microseconds."""
    rows = []
    for f in sorted(raw.glob("*.json")):
        data = json.loads(f.read_text())
        for b in data.get("benchmarks", []):
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            scale = UNIT_TO_US[b.get("time_unit", "ns")]
            counters = {k: v for k, v in b.items()
                        if k not in ("name", "run_name", "run_type", "aggregate_name", "aggregate_unit", "family_index",
                                     "per_family_instance_index", "repetitions", "repetition_index", "threads",
                                     "iterations", "real_time", "cpu_time", "time_unit")
                        and isinstance(v, (int, float))}
            rows.append({"binary": f.stem, "name": b.get("run_name", b["name"]),
                         "cpu_us": b["cpu_time"] * scale, "real_us": b["real_time"] * scale, "counters": counters})
    return rows


def pipelines(runs):
    out = {}
    for metrics_file in sorted(runs.glob("*/metrics.json")):
        name = metrics_file.parent.name
        m = json.loads(metrics_file.read_text())
        entry = {
            "pipeline": m.get("pipeline"),
            "sim_duration_s": m.get("sim_duration_s"),
            "real_time_factor": m.get("real_time_factor"),
            "processing_real_time_factor": m.get("processing_real_time_factor"),
            "wall_s": m.get("timing", {}).get("wall_s"),
            "source_s": m.get("timing", {}).get("source_s"),
            "stages": m.get("timing", {}).get("stages", {}),
        }
        slam = m.get("nodes", {}).get("slam", {}).get("counters", {})
        if "walls" in slam:
            entry["map_walls"] = slam["walls"]
        entry["interrupted"] = m.get("interrupted", False)
        ate_file = runs / name / "ate.json"
        if ate_file.exists():
            entry["ate_rmse_m"] = json.loads(ate_file.read_text()).get("ate_rmse_m")
        time_file = runs / f"{name}.time"
        if time_file.exists():
            fields = time_file.read_text().split()[-4:]
            elapsed, user, system, rss_kb = (float(x) for x in fields)
            entry.update({"process_elapsed_s": elapsed, "process_cpu_s": user + system, "peak_rss_mb": rss_kb / 1024})
            if entry["sim_duration_s"]:
                entry["process_real_time_factor"] = entry["sim_duration_s"] / max(1e-9, elapsed)
        out[name] = entry
    return out


def apps(runs):
    """MRPT's icp-slam application, timed on the rawlog of a wallslam run (icp_slam_app_X beside slam_rawlog_X)."""
    out = {}
    for time_file in sorted(runs.glob("*.app.time")):
        name = time_file.name[: -len(".app.time")]
        elapsed, user, system, rss_kb = (float(x) for x in time_file.read_text().split()[-4:])
        out[name] = {"input": name[len("icp_slam_app_"):], "process_elapsed_s": elapsed,
                     "process_cpu_s": user + system, "peak_rss_mb": rss_kb / 1024,
                     "cut": (runs / f"{name}.app.cut").exists()}
    return out


def app_pairs(results):
    """(rawlog, the icp-slam app's timing, slam_rawlog.yaml's on the same rawlog) for every app run."""
    for app in results.get("apps", {}).values():
        ours = results["pipelines"].get(f"slam_rawlog_{app['input']}")
        if ours and ours.get("process_cpu_s"):
            yield app["input"], app, ours


def at_least(app):
    return "≥ " if app.get("cut") else ""


def app_section(results):
    rows = [f"| {rawlog} | {fmt(ours['process_elapsed_s'], 2)} / {fmt(ours['process_cpu_s'], 2)} / "
            f"{fmt(ours['peak_rss_mb'], 0)} | {at_least(app)}{fmt(app['process_elapsed_s'], 2)} / {at_least(app)}"
            f"{fmt(app['process_cpu_s'], 2)} / {fmt(app['peak_rss_mb'], 0)} | "
            f"{at_least(app)}{app['process_cpu_s'] / ours['process_cpu_s']:,.1f}× |"
            for rawlog, app, ours in app_pairs(results)]
    if not rows:
        return []
    return ["", "## Against MRPT's icp-slam application", "",
            "The same rawlog through the whole `slam_rawlog.yaml` process (3-D outputs on) and through MRPT's",
            "`icp-slam` application with its classic demo settings (no windows, no 3-D scene). An application run",
            "cut at `APP_SECONDS` shows ≥: its times, and the ratio, are lower bounds.", "",
            "| rawlog | slam_rawlog.yaml: elapsed / CPU (s) / peak RSS (MB) | icp-slam app: elapsed / CPU (s) / peak RSS (MB) | CPU ratio |",
            "| --- | --- | --- | --- |"] + rows


def app_targets(results):
    return [{"target": f"≥ 10× less CPU than MRPT's icp-slam app ({rawlog} rawlog, whole process)",
             "measured": f"{at_least(app)}{app['process_cpu_s'] / ours['process_cpu_s']:,.1f}× "
                         f"({fmt(ours['process_cpu_s'], 2)} s against {at_least(app)}{fmt(app['process_cpu_s'], 2)} s)",
             "met": app["process_cpu_s"] / ours["process_cpu_s"] >= 10}
            for rawlog, app, ours in app_pairs(results)]


def scan_update_plot(rows, path):
    fig, ax = plt.subplots(figsize=(6, 4), dpi=110)
    for label, family, style in (("EKF", "BM_ScanUpdate_Ekf/", "o-"), ("CEKF", "BM_ScanUpdate_Cekf/", "s--")):
        points = sorted((int(r["name"].split("/")[1]), r["cpu_us"]) for r in rows if r["name"].startswith(family))
        if points:
            ax.plot([p[0] for p in points], [p[1] for p in points], style, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("walls in the map")
    ax.set_ylabel("time per scan (µs, CPU)")
    ax.set_title("Per-scan filter update against map size")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def stage_plot(run, title, path):
    stages = sorted(run["stages"].items(), key=lambda kv: -kv[1].get("total_s", 0))
    if not stages:
        return False
    fig, ax = plt.subplots(figsize=(6, 0.4 * len(stages) + 1.2), dpi=110)
    names = [s[0] for s in stages][::-1]
    totals = [s[1].get("total_s", 0) for s in stages][::-1]
    ax.barh(names, totals, color="#4477aa")
    ax.set_xlabel("CPU time in the stage (s)")
    ax.set_title(title)
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def rtf_plot(pipes, path):
    names = [n for n, p in pipes.items() if p.get("process_real_time_factor")]
    if not names:
        return False
    fig, ax = plt.subplots(figsize=(6.5, 0.7 * len(names) + 1.5), dpi=110)
    y = list(range(len(names)))
    whole = [pipes[n]["process_real_time_factor"] for n in names]
    chain = [pipes[n].get("processing_real_time_factor") or 1 for n in names]
    ax.barh([v + 0.2 for v in y], [w - 1 for w in whole], left=1, height=0.4, color="#228833", label="whole process")
    ax.barh([v - 0.2 for v in y], [c - 1 for c in chain], left=1, height=0.4, color="#ccbb44",
            label="without the source")
    ax.set_yticks(y, names)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("real-time factor (log)")
    ax.set_title("Whole pipelines: input time over elapsed time")
    ax.grid(True, axis="x", which="both", alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def fmt(v, digits=1):
    if v is None:
        return "-"
    return f"{v:,.{digits}f}"


def markdown(results, plots):
    m = results["machine"]
    lines = [
        "# Performance",
        "",
        "Generated by `make bench` (`scripts/bench.sh`, `scripts/bench_report.py`) from `bench/results.json`;",
        "do not edit by hand. Timings are medians of three repetitions (benchmarks) or one run (pipelines) on:",
        "",
        f"- CPU: {m['cpu']} ({m['cores']} cores seen); a benchmark uses one, a pipeline up to two (the",
        "  compressed filter's merges and sinks with `thread: true` run beside the rest: CPU time above elapsed)",
        f"- compiler: {m['compiler']}, build type {m['build_type']}",
        f"- revision: {m['revision']}, {m['date']}",
        "",
        "## Filters: per-scan update against map size",
        "",
        f"![per-scan update]({plots['scan_update']})" if "scan_update" in plots else "(no plots: python3-matplotlib missing)",
        "",
        "| benchmark | CPU time | counters |",
        "| --- | --- | --- |",
    ]
    for r in results["benchmarks"]:
        counters = ", ".join(f"{k} {v:g}" for k, v in sorted(r["counters"].items()))
        t = r["cpu_us"]
        shown = f"{t / 1e3:,.2f} ms" if t >= 1e3 else f"{t:,.2f} µs"
        lines.append(f"| `{r['binary']}` {r['name']} | {shown} | {counters} |")
    lines += [
        "",
        "## Whole pipelines",
        "",
        "The mock town drive (1,355 s simulated, 6,776 scans): `slam_sim.yaml` runs the simulator in the process;",
        "`slam_rawlog.yaml` and `icp_rawlog.yaml` play the same drive from its rawlog. A real log, when the shared",
        "datasets are there, goes through the same two pipelines after `import-carmen --odometry-noise standard`.",
        "Real-time factor = input time / elapsed time; *without the source* leaves out the time the source",
        "node took to produce its messages (for the simulator, the simulation).",
        "",
    ]
    if plots.get("rtf"):
        lines += [f"![real-time factors]({plots['rtf']})", ""]
    lines += [
        "| pipeline | input (s) | elapsed (s) | CPU (s) | peak RSS (MB) | real-time factor | without the source |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, p in results["pipelines"].items():
        lines.append(f"| {name} | {fmt(p.get('sim_duration_s'), 0)} | {fmt(p.get('process_elapsed_s'), 2)} | "
                     f"{fmt(p.get('process_cpu_s'), 2)} | {fmt(p.get('peak_rss_mb'), 0)} | "
                     f"{fmt(p.get('process_real_time_factor'), 0)} | {fmt(p.get('processing_real_time_factor'), 0)} |")
    # The stage tables stand without matplotlib; only the bar charts need it.
    for name, p in results["pipelines"].items():
        if not p.get("stages"):
            continue
        plot = plots.get("stages", {}).get(name)
        lines += ["", f"### Stages of {name}", ""] + ([f"![stages of {name}]({plot})", ""] if plot else [])
        lines += ["| stage | calls | total (s) | median (µs) | p99 (µs) | max (µs) |",
                  "| --- | --- | --- | --- | --- | --- |"]
        for stage, t in sorted(p["stages"].items(), key=lambda kv: -kv[1].get("total_s", 0)):
            lines.append(f"| {stage} | {t.get('calls', 0)} | {fmt(t.get('total_s'), 3)} | {fmt(t.get('median_us'))} | "
                         f"{fmt(t.get('p99_us'))} | {fmt(t.get('max_us'))} |")
    lines += app_section(results)
    lines += city_section(results)
    lines += ["", "## Targets", "", "| target | measured | met |", "| --- | --- | --- |"]
    for row in results["targets"]:
        lines.append(f"| {row['target']} | {row['measured']} | {'yes' if row['met'] else 'no'} |")
    lines += [""]
    return "\n".join(lines)


def scan_update_us(results, family, walls):
    for r in results["benchmarks"]:
        if r["name"] == f"{family}/{walls}":
            return r["cpu_us"]
    return None


def city_run(results):
    """The city drive's timing and its SLAM stage's, or (None, None) when it was left out."""
    city = results["pipelines"].get("city_1km")
    return (city, city["stages"].get("slam", {})) if city else (None, None)


def city_section(results):
    city, slam = city_run(results)
    if not city:
        return []
    ekf, cekf = scan_update_us(results, "BM_ScanUpdate_Ekf", 5000), scan_update_us(results, "BM_ScanUpdate_Cekf", 5000)
    lines = [
        "",
        "## The 1 km city",
        "",
        "`share/worlds/city_1km.yaml` (450 buildings) and its 25.2 km route through `slam_sim.yaml` with the",
        "compressed EKF, the 3-D outputs on, in one process (the simulator included):",
        "",
        "| input (s) | elapsed (s) | real-time factor | peak RSS (MB) | map walls | ATE (se2) | SLAM p99 first / last minute | SLAM max |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
        f"| {fmt(city.get('sim_duration_s'), 0)} | {fmt(city.get('process_elapsed_s'), 1)} | "
        f"{fmt(city.get('process_real_time_factor'), 0)}× | {fmt(city.get('peak_rss_mb'), 0)} | "
        f"{city.get('map_walls', '-')} | {fmt(city.get('ate_rmse_m'), 2)} m | "
        f"{fmt(slam.get('p99_first_minute_us'))} / {fmt(slam.get('p99_last_minute_us'))} µs | "
        f"{fmt((slam.get('max_us') or 0) / 1e3, 1)} ms |",
        "",
    ]
    if ekf and cekf:
        lines += [f"At 5,000 walls (`bench_filters`) a scan costs the EKF {ekf / 1e3:,.1f} ms and the compressed EKF "
                  f"{cekf:,.1f} µs: {ekf / cekf:,.0f}× more.", ""]
    return lines


def city_targets(results):
    city, slam = city_run(results)
    if not city:
        return []
    first, last, worst = slam.get("p99_first_minute_us"), slam.get("p99_last_minute_us"), slam.get("max_us")
    walls, rtf = city.get("map_walls"), city.get("process_real_time_factor")
    return [
        {"target": "city_1km: the drive completes", "measured": "interrupted" if city.get("interrupted") else "completed",
         "met": not city.get("interrupted")},
        {"target": "city_1km: ≥ 2,000 walls in the final map", "measured": f"{walls}", "met": bool(walls and walls >= 2000)},
        {"target": "city_1km: SLAM p99 of the last minute ≤ 2× the first's",
         "measured": f"{fmt(last)} µs against {fmt(first)} µs",
         "met": bool(first and last is not None and last <= 2 * first)},
        {"target": "city_1km: no scan's SLAM over 100 ms", "measured": f"{fmt((worst or 0) / 1e3, 1)} ms",
         "met": bool(worst is not None and worst <= 1e5)},
        {"target": "city_1km: whole process ≥ 200× real time", "measured": f"{fmt(rtf, 0)}×",
         "met": bool(rtf and rtf >= 200)},
    ]


def targets(results):
    rows = []
    pipes = results["pipelines"]
    walls = [r for r in results["benchmarks"] if r["name"].startswith("BM_RangeWeightedHough/")]
    if "slam_rawlog_mock_town" in pipes:
        p = pipes["slam_rawlog_mock_town"]
        chain = p.get("processing_real_time_factor")
        whole = p.get("process_real_time_factor")
        rows.append({"target": f"SLAM chain on the mock town drive ≥ {TARGETS['chain_rtf']:,}× real time",
                     "measured": f"{fmt(chain, 0)}×", "met": bool(chain and chain >= TARGETS["chain_rtf"])})
        rows.append({"target": f"whole slam_rawlog.yaml process ≥ {TARGETS['process_rtf']:,}× real time",
                     "measured": f"{fmt(whole, 0)}×", "met": bool(whole and whole >= TARGETS["process_rtf"])})
    if "slam_rawlog_mock_town" in pipes and "icp_rawlog_mock_town" in pipes:
        slam = pipes["slam_rawlog_mock_town"].get("process_cpu_s")
        icp = pipes["icp_rawlog_mock_town"].get("process_cpu_s")
        if slam and icp:
            rows.append({"target": "≥ 10× less CPU than ICP-SLAM (in-framework plugin) on the mock town rawlog",
                         "measured": f"{icp / slam:.1f}× ({fmt(slam, 2)} s against {fmt(icp, 2)} s)",
                         "met": icp / slam >= 10})
    for w in walls:
        rows.append({"target": f"walls ≤ {TARGETS['walls_us']} µs per 181-beam scan ({w['name']})",
                     "measured": f"{w['cpu_us']:.1f} µs", "met": w["cpu_us"] <= TARGETS["walls_us"]})
    return rows + app_targets(results) + city_targets(results)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default="bench", help="folder scripts/bench.sh wrote (raw/, runs/)")
    ap.add_argument("--build", default="build", help="the build folder that was measured")
    ap.add_argument("--docs", default="docs", help="where performance.md and its plots go")
    args = ap.parse_args()
    bench, docs = pathlib.Path(args.bench), pathlib.Path(args.docs)
    rows = benchmarks(bench / "raw")
    if not rows:
        sys.exit(f"bench_report: no benchmark results in {bench / 'raw'} (run scripts/bench.sh)")
    results = {
        "machine": {"cpu": cpu_model(), "cores": len([l for l in pathlib.Path("/proc/cpuinfo").read_text().splitlines()
                                                      if l.startswith("processor")]),
                    "compiler": compiler(args.build), "build_type": build_type(args.build), "revision": revision(),
                    "date": datetime.date.today().isoformat()},
        "benchmarks": rows,
        "pipelines": pipelines(bench / "runs"),
        "apps": apps(bench / "runs"),
    }
    results["targets"] = targets(results)
    (bench / "results.json").write_text(json.dumps(results, indent=2) + "\n")

    plot_dir = docs / "performance"
    plot_dir.mkdir(parents=True, exist_ok=True)
    plots = {"stages": {}}
    if plt is None:
        print("bench_report: no matplotlib (python3-matplotlib): tables only", file=sys.stderr)
    else:
        draw_plots(results, plot_dir, plots)
    (docs / "performance.md").write_text(markdown(results, plots))
    print(f"bench_report: {bench / 'results.json'}, {docs / 'performance.md'}")


def draw_plots(results, plot_dir, plots):
    rows = results["benchmarks"]
    scan_update_plot(rows, plot_dir / "scan_update.png")
    plots["scan_update"] = "performance/scan_update.png"
    if rtf_plot(results["pipelines"], plot_dir / "real_time_factor.png"):
        plots["rtf"] = "performance/real_time_factor.png"
    for name in ("slam_rawlog_mock_town",):
        if name in results["pipelines"] and stage_plot(results["pipelines"][name], f"Stages of {name}",
                                                       plot_dir / f"stages_{name}.png"):
            plots["stages"][name] = f"performance/stages_{name}.png"


if __name__ == "__main__":
    main()
