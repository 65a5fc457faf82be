#!/usr/bin/python3
"""Runs the scene benchmarks and writes benchmarks/results/<machine>.json, a Markdown table
(<machine>.md) and PNG plots (matplotlib): time per step by collision mode and scene, and
penetration / stack height over time (from `ssv simulate --json --samples`). MuJoCo is the
peer: BM_SceneStep/<scene>/mujoco in the benchmarks, and a `--sim` item SCENE:mujoco exports the
scene (`ssv simulate SCENE --mjcf ... --seconds 0`) and steps it with ssv_mujoco_run.

Usage (Debian python3 with python3-matplotlib): benchmarks/scripts/bench_report.py [--build BUILD_DIR] [--machine NAME] [--filter REGEX]
                               [--seconds S] [--skip-bench] [--skip-sim]
Default filter: every BM_SceneStep (drop15/hull decomposes once, ~90 s, then uses the cache;
pile250/pile1000 run in the ssv and bullet modes only). Plots: time per step by mode and scene,
step time against body count (drop15 15, pile250 250, pile1000 1,000) for ssv and bullet, and
penetration / stack height over time.
"""
import argparse
import json
import os
import platform
import re
import socket
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_bench(build, regex):
    exe = os.path.join(build, "benchmarks", "ssv_bench")
    out = subprocess.run([exe, "--benchmark_filter=" + regex, "--benchmark_format=json"],
                         cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    return json.loads(out)


def run_sim(build, scene, mode, seconds):
    exe = os.path.join(build, "cli", "ssv")
    if mode == "mujoco":
        with tempfile.TemporaryDirectory() as tmp:
            xml = os.path.join(tmp, scene + ".xml")
            info = json.loads(subprocess.run(
                [exe, "simulate", scene, "--mjcf", xml, "--seconds", "0", "--quiet", "--json"],
                cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout)
            stack = ["--stack"] if "standing" in info else []
            out = subprocess.run([os.path.join(build, "benchmarks", "ssv_mujoco_run"), xml,
                                  "--seconds", str(seconds), "--samples", "--scene", scene] + stack,
                                 cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
        return json.loads(out)
    out = subprocess.run([exe, "simulate", scene, "--collision", mode, "--seconds", str(seconds),
                          "--json", "--samples"], cwd=ROOT, check=True,
                         stdout=subprocess.PIPE, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--machine", default=socket.gethostname())
    ap.add_argument("--filter", default="BM_SceneStep/(tori50|drop15|pile250|pile1000)/")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--sim", default="tori50:ssv,tori50:bullet,tori50:mesh,tori50:mujoco,"
                    "drop15:ssv,drop15:bullet,drop15:mujoco",
                    help="scene:mode list for the over-time plots")
    ap.add_argument("--skip-bench", action="store_true")
    ap.add_argument("--skip-sim", action="store_true")
    args = ap.parse_args()

    outdir = os.path.join(ROOT, "benchmarks", "results")
    os.makedirs(outdir, exist_ok=True)
    base = os.path.join(outdir, args.machine)
    result = {"machine": args.machine, "platform": platform.platform(), "benchmarks": [],
              "runs": []}
    if os.path.exists(base + ".json"):
        with open(base + ".json") as f:
            old = json.load(f)
        result["benchmarks"] = old.get("benchmarks", [])  # merged with the new results
        if args.skip_sim:
            result["runs"] = old.get("runs", [])
    if not args.skip_bench:
        print("running ssv_bench --benchmark_filter=" + args.filter, file=sys.stderr)
        bench = run_bench(args.build, args.filter)
        result["context"] = bench.get("context", {})
        old = {(b["scene"], b["collision"]): b for b in result["benchmarks"]}
        for b in bench["benchmarks"]:
            m = re.match(r"BM_SceneStep/([^/]+)/([^/]+)", b["name"])
            if not m or b.get("error_occurred"):
                continue
            ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
            old[(m.group(1), m.group(2))] = {
                "scene": m.group(1), "collision": m.group(2), "ms_per_step": ms,
                "steps": b["iterations"], "contacts": b.get("contacts"),
                "max_penetration_m": b.get("max_penetration_m"),
                "max_penetration_run_m": b.get("max_penetration_run_m")}
        order = {"tori50": 0, "drop15": 1, "pile250": 2, "pile1000": 3,
                 "ssv": 0, "bullet": 1, "mesh": 2, "hull": 3, "mujoco": 4}
        result["benchmarks"] = sorted(old.values(), key=lambda b: (order.get(b["scene"], 9),
                                                                   order.get(b["collision"], 9)))
    if not args.skip_sim:
        for item in args.sim.split(","):
            scene, mode = item.split(":")
            print("running ssv simulate %s --collision %s" % (scene, mode), file=sys.stderr)
            result["runs"].append(run_sim(args.build, scene, mode, args.seconds))

    tmp = base + ".json.tmp"
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1, sort_keys=True)
    os.replace(tmp, base + ".json")

    # Markdown table.
    lines = ["| scene | collision | ms/step | steps | contacts | max penetration (m) |",
             "|---|---|---:|---:|---:|---:|"]
    # (max penetration: the deepest contact after the timed window; MuJoCo's is −min dist)
    by = {(b["scene"], b["collision"]): b for b in result["benchmarks"]}
    for b in result["benchmarks"]:
        lines.append("| %s | %s | %.3f | %d | %s | %s |" % (
            b["scene"], b["collision"], b["ms_per_step"], b["steps"],
            "%d" % b["contacts"] if b.get("contacts") is not None else "",
            "%.2g" % b["max_penetration_m"] if b.get("max_penetration_m") is not None else ""))
    ratios = []
    for scene in ("tori50", "drop15", "pile250", "pile1000"):
        s = by.get((scene, "ssv"))
        for other in ("bullet", "mesh", "hull", "mujoco"):
            o = by.get((scene, other))
            if s and o:
                ratios.append("- %s: ssv / %s = %.4f" % (scene, other, s["ms_per_step"] / o["ms_per_step"]))
    if result["runs"]:
        lines += ["", "| scene | collision | s | ms/step mean | max penetration (m) | "
                  "penetration at end (m) | KE at end (J) | top start (m) | top end (m) | max tilt (°) | standing |",
                  "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
        for r in result["runs"]:
            lines.append("| %s | %s | %g | %.3f | %.3g | %.3g | %.3g | %s | %s | %s | %s |" % (
                r["scene"], r["collision"], r["seconds"], r["ms_per_step"]["mean"],
                r["max_penetration"], r["penetration_at_end"], r["kinetic_energy_end"],
                "%.3f" % r["top_height_start"] if "top_height_start" in r else "",
                "%.3f" % r["top_height_end"] if "top_height_end" in r else "",
                "%.2f" % r["max_tilt_deg"] if "max_tilt_deg" in r else "", r.get("standing", "")))
    md = "\n".join(lines + [""] + ratios) + "\n"
    md += ("\n![time per step](%s_ms_per_step.png) ![over time](%s_over_time.png)"
           " ![step time against body count](%s_scaling.png)\n") % (
        args.machine, args.machine, args.machine)
    with open(base + ".md", "w") as f:
        f.write(md)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if result["benchmarks"]:
        fig, ax = plt.subplots(figsize=(7, 4))
        scenes = sorted({b["scene"] for b in result["benchmarks"]}, reverse=True)
        modes = ["ssv", "bullet", "mesh", "hull", "mujoco"]
        w = 0.16
        for k, mode in enumerate(modes):
            xs, ys = [], []
            for i, sc in enumerate(scenes):
                if (sc, mode) in by:
                    xs.append(i + (k - 2) * w)
                    ys.append(by[(sc, mode)]["ms_per_step"])
            if xs:
                ax.bar(xs, ys, w, label=mode, color="C%d" % k)
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(scenes)
        ax.set_yscale("log")
        ax.set_ylabel("ms per 240 Hz step")
        ax.legend()
        fig.tight_layout()
        fig.savefig(base + "_ms_per_step.png", dpi=100)
    # Step time against body count (drop15, pile250, pile1000) for ssv and bullet.
    counts = [("drop15", 15), ("pile250", 250), ("pile1000", 1000)]
    if any((sc, m) in by for sc, _ in counts for m in ("ssv", "bullet")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for k, mode in enumerate(("ssv", "bullet")):
            pts = [(n, by[(sc, mode)]["ms_per_step"]) for sc, n in counts if (sc, mode) in by]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=mode, color="C%d" % k)
        ax.plot([15, 1000], [1000.0 / 240] * 2, "k--", linewidth=0.8, label="real time (240 Hz)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("bodies (drop15, pile250, pile1000)")
        ax.set_ylabel("ms per 240 Hz step")
        ax.legend()
        fig.tight_layout()
        fig.savefig(base + "_scaling.png", dpi=100)
    runs = [r for r in result["runs"] if "samples" in r]
    if runs:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for r in runs:
            s = r["samples"]
            label = "%s/%s" % (r["scene"], r["collision"])
            a1.plot(s["t"], [1000 * p for p in s["penetration"]], label=label)
            a2.plot(s["t"], s["top_height"], label=label)
        a1.set_ylabel("max penetration (mm)")
        a2.set_ylabel("top height (m)")
        a2.set_xlabel("time (s)")
        a1.legend()
        fig.tight_layout()
        fig.savefig(base + "_over_time.png", dpi=100)
    print(md)


if __name__ == "__main__":
    main()
