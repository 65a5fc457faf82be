#!/usr/bin/env python3
"""Runs `ssv approximate --json` on every closed, manifold CGAL demo mesh with >= 1000 triangles
and prints a Markdown table: mesh | triangles | SSVs | eps/diag | Hausdorff/diag | seconds.

usage: docs/scripts/approx_table.py [--ssv BUILD/cli/ssv] [--meshes data/meshes]
                               [--list ../shared/data/cgal-meshes.tsv] [--min-triangles 1000]
                               [--method medial] [--out-dir DIR] [--compare-kmeans]
                               [files...] [extra ssv options...]
The mesh list is the TSV written by the mesh survey (columns file, T, closed, manifold, ...);
without it every *.off in --meshes is tried. Python 3 standard library only.

--compare-union [--set cad|organic] (issue 21): per mesh the default method (auto) and, with
--iou, `--method medial` (the paper's path), `--method kmeans --clusters <auto's count>` and
`--method components` (one SSV per component); columns SSVs, union eps/diag, IoU,
Hausdorff/diag and the paper's eps/diag of each, and a median row. --set cad is the 13 CGAL
machined parts of issue 21, --set organic the eight organic meshes it must not regress.

--compare-errors [--set ...] [--before OLD/cli/ssv] [--before-args '--no-refine']
[--after-args '--organic-edit']: per mesh the
default method's SSVs, its
union eps/diag (area-uniform over the union's surface), the samples that mean is over, the paper's
eps/diag (eq. 2), IoU and Hausdorff/diag, side by side, and a median row; with --before, an older
build's (or, with --before-args, the same build's with those options) union eps/diag, paper
eps/diag, IoU and Hausdorff/diag on the same mesh as well. --set holdout-organic / holdout-cad /
holdout-machined are CGAL meshes no issue names (for checks outside the tuned sets).

--compare-kmeans (like the paper's Fig. 11): runs the medial method, then the k-means baseline
(`--method kmeans --clusters <medial SSV count>`) on each mesh, both with --iou, and prints one
table with the columns of both methods and a median row.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def find_ssv():
    for d in ("build", "build-fit", "build-release"):
        p = os.path.join(ROOT, d, "cli", "ssv")
        if os.access(p, os.X_OK):
            return p
    return "ssv"


def mesh_list(args):
    if args.list and os.path.exists(args.list):
        with open(args.list, newline="") as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        names = [r["file"] for r in rows
                 if r.get("closed") == "Y" and r.get("manifold") == "Y"
                 and int(r.get("T", "0") or 0) >= args.min_triangles]
        return sorted(names)
    return sorted(n for n in os.listdir(args.meshes) if n.endswith(".off"))


def run(args, path, out, method_args, extra):
    """Runs one `ssv approximate --json`; returns (json, None) or (None, error line)."""
    cmd = [args.ssv, "approximate", path, "-o", out, "--json", "--quiet"] + method_args + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        return None, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    return json.loads(p.stdout), None


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    if n == 0:
        return float("nan")
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def compare(args, extra, out_dir):
    if "--iou" not in extra:
        extra = extra + ["--iou"]
    cols = ("SSVs", "ε/diag", "Hausdorff/diag", "IoU", "seconds")
    print("| mesh | triangles | " + " | ".join("medial " + c for c in cols) + " | "
          + " | ".join("k-means " + c for c in cols) + " |")
    print("|---|---:|" + "---:|" * (2 * len(cols)))
    failures = 0
    rows = []
    for name in args.files or mesh_list(args):
        path = name if os.path.sep in name else os.path.join(args.meshes, name)
        stem = os.path.splitext(os.path.basename(name))[0]
        med, err = run(args, path, os.path.join(out_dir, stem + ".medial.ssv.json"),
                       ["--method", "medial"], extra)
        if med is None:
            failures += 1
            print("| %s | – | FAILED (medial): %s |" % (stem, err))
            continue
        km, err = run(args, path, os.path.join(out_dir, stem + ".kmeans.ssv.json"),
                      ["--method", "kmeans", "--clusters", str(med["ssvs"])], extra)
        if km is None:
            failures += 1
            print("| %s | – | FAILED (kmeans): %s |" % (stem, err))
            continue
        rows.append((med, km))

        def cells(j):
            return "%d | %.3f %% | %.3f %% | %.3f | %.2f" % (
                j["ssvs"], 100.0 * j["epsilon_over_diag"], 100.0 * j["hausdorff_over_diag"],
                j["iou"], j["seconds"])
        print("| %s | %d | %s | %s |" % (stem, med["triangles"], cells(med), cells(km)))
        sys.stdout.flush()
    if rows:
        def med_cells(k):
            js = [r[k] for r in rows]
            return "%g | %.3f %% | %.3f %% | %.3f | %.2f" % (
                median([j["ssvs"] for j in js]), 100.0 * median([j["epsilon_over_diag"] for j in js]),
                100.0 * median([j["hausdorff_over_diag"] for j in js]),
                median([j["iou"] for j in js]), median([j["seconds"] for j in js]))
        print("| **median** | %g | %s | %s |" % (median([r[0]["triangles"] for r in rows]),
                                              med_cells(0), med_cells(1)))
    return 1 if failures else 0


SETS = {
    "cad": ["cube-meshed", "anchor", "couplingdown", "cheese", "fandisk", "fandisk_large", "handle",
            "helmet", "pinion", "rotor", "rotor_small", "spool", "turbine"],
    "organic": ["armadillo", "bunny00", "dino", "homer", "elephant", "hand", "femur", "knot1"],
    "holdout-organic": ["bear", "blobby", "cactus", "retinal", "triceratops", "bull", "camel",
                        "cow", "elk"],
    "holdout-cad": ["anchor_dense", "pinion_small"],
    "holdout-machined": ["anchor_dense", "pinion_small", "joint", "itemb", "part", "dragknob",
                         "pipe", "u", "cross", "oblong", "blade"],
}
UNION_METHODS = (("auto", []), ("medial", ["--method", "medial"]), ("kmeans", None),
                 ("components", ["--method", "components"]))


def union_cells(j):
    return "%d | %.2f %% | %.3f | %.1f %% | %.2f %%" % (
        j["ssvs"], 100.0 * j["union_epsilon_over_diag"], j["iou"],
        100.0 * j["union_hausdorff_over_diag"], 100.0 * j["epsilon_over_diag"])


def compare_union(args, extra, out_dir):
    """Default (auto) vs medial vs k-means at auto's count vs one SSV per component."""
    if "--iou" not in extra:
        extra = extra + ["--iou"]
    names = args.files or [n + ".off" for n in SETS[args.set]]
    cols = ("SSVs", "union ε/diag", "IoU", "Hausdorff/diag", "paper ε/diag")
    print("| mesh | " + " | ".join("%s %s" % (m, c) for m, _ in UNION_METHODS for c in cols)
          + " | auto kept |")
    print("|---|" + "---:|" * (len(cols) * len(UNION_METHODS)) + "---|")
    failures = 0
    rows = []
    for name in names:
        path = name if os.path.sep in name else os.path.join(args.meshes, name)
        stem = os.path.splitext(os.path.basename(name))[0]
        row = []
        for label, margs in UNION_METHODS:
            if margs is None:  # k-means at the default's SSV count
                margs = ["--method", "kmeans", "--clusters", str(row[0]["ssvs"])]
            j, err = run(args, path, os.path.join(out_dir, "%s.%s.ssv.json" % (stem, label)),
                         margs, extra)
            if j is None:
                print("| %s | FAILED (%s): %s |" % (stem, label, err))
                failures += 1
                break
            row.append(j)
        if len(row) != len(UNION_METHODS):
            continue
        rows.append(row)
        print("| %s | %s | %s |" % (stem, " | ".join(union_cells(j) for j in row),
                                   row[0].get("decomposition", "?")))
        sys.stdout.flush()
    if rows:
        med = []
        for k in range(len(UNION_METHODS)):
            js = [r[k] for r in rows]
            med.append("%g | **%.2f %%** | **%.3f** | **%.1f %%** | %.2f %%" % (
                median([j["ssvs"] for j in js]),
                100.0 * median([j["union_epsilon_over_diag"] for j in js]),
                median([j["iou"] for j in js]),
                100.0 * median([j["union_hausdorff_over_diag"] for j in js]),
                100.0 * median([j["epsilon_over_diag"] for j in js])))
        print("| **median** | %s | |" % " | ".join(med))
    return 1 if failures else 0


def error_cells(j):
    return "%d | %.3f %% | %d | %.3f %% | %.3f | %.1f %%" % (
        j["ssvs"], 100.0 * j["union_epsilon_over_diag"], j.get("union_samples", 0),
        100.0 * j["epsilon_over_diag"], j["iou"], 100.0 * j["union_hausdorff_over_diag"])


def compare_errors(args, extra, out_dir):
    """The default method's union error (area-true), the paper's eps and IoU side by side."""
    if "--iou" not in extra:
        extra = extra + ["--iou"]
    names = args.files or [n + ".off" for n in SETS[args.set]]
    if args.before_args is not None and not args.before:
        args.before = args.ssv
    before = (["before union ε/diag", "before paper ε/diag", "before IoU", "before Hausdorff/diag"]
              if args.before else [])
    cols = ["SSVs", "union ε/diag", "union samples", "paper ε/diag", "IoU", "Hausdorff/diag"]
    enclose = "--enclose" in extra
    if enclose:
        cols += ["outside volume", "sticks out/diag", "uncovered/diag"]
    print("| mesh | " + " | ".join(cols + before) + " | kept |")
    print("|---|" + "---:|" * (len(cols) + len(before)) + "---|")
    failures, rows = 0, []
    for name in names:
        path = name if os.path.sep in name else os.path.join(args.meshes, name)
        stem = os.path.splitext(os.path.basename(name))[0]
        j, err = run(args, path, os.path.join(out_dir, stem + ".ssv.json"),
                     (args.after_args or "").split(), extra)
        old = None
        if j is not None and args.before:
            old_args = argparse.Namespace(**dict(vars(args), ssv=args.before))
            old, err = run(old_args, path, os.path.join(out_dir, stem + ".before.ssv.json"),
                           (args.before_args or "").split(), extra)
        if j is None or (args.before and old is None):
            print("| %s | FAILED: %s |" % (stem, err))
            failures += 1
            continue
        rows.append((j, old))
        old_cells = (" | %.3f %% | %.3f %% | %.3f | %.1f %%" % (
            100.0 * old["union_epsilon_over_diag"], 100.0 * old["epsilon_over_diag"], old["iou"],
            100.0 * old["union_hausdorff_over_diag"]) if old else "")
        out_cells = (" | %.3f | %.2f %% | %.1e" % (
            j.get("outside_volume_fraction", float("nan")),
            100.0 * j["union_ssv_to_mesh_max_over_diag"],
            j.get("enclosure_uncovered_over_diag", float("nan"))) if enclose else "")
        print("| %s | %s%s%s | %s |" % (stem, error_cells(j), out_cells, old_cells,
                                       j.get("decomposition", "?")))
        sys.stdout.flush()
    if rows:
        js = [r[0] for r in rows]
        cells = "%g | **%.3f %%** | %g | %.3f %% | **%.3f** | %.1f %%" % (
            median([j["ssvs"] for j in js]), 100.0 * median([j["union_epsilon_over_diag"] for j in js]),
            median([j.get("union_samples", 0) for j in js]),
            100.0 * median([j["epsilon_over_diag"] for j in js]), median([j["iou"] for j in js]),
            100.0 * median([j["union_hausdorff_over_diag"] for j in js]))
        if enclose:
            cells += " | %.3f | %.2f %% | max %.1e" % (
                median([j.get("outside_volume_fraction", float("nan")) for j in js]),
                100.0 * median([j["union_ssv_to_mesh_max_over_diag"] for j in js]),
                max([j.get("enclosure_uncovered_over_diag", float("nan")) for j in js]))
        if args.before:
            olds = [r[1] for r in rows]
            cells += " | %.3f %% | %.3f %% | %.3f | %.1f %%" % (
                100.0 * median([o["union_epsilon_over_diag"] for o in olds]),
                100.0 * median([o["epsilon_over_diag"] for o in olds]),
                median([o["iou"] for o in olds]),
                100.0 * median([o["union_hausdorff_over_diag"] for o in olds]))
        print("| **median** | %s | |" % cells)
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ssv", default=find_ssv())
    ap.add_argument("--meshes", default=os.path.join(ROOT, "data", "meshes"))
    ap.add_argument("--list", default=os.path.join(ROOT, "..", "shared", "data", "cgal-meshes.tsv"))
    ap.add_argument("files", nargs="*", help="meshes to run (default: every mesh of --list)")
    ap.add_argument("--min-triangles", type=int, default=1000)
    ap.add_argument("--method", default="medial")
    ap.add_argument("--compare-kmeans", action="store_true",
                    help="medial vs k-means at the same SSV count, one table with a median row")
    ap.add_argument("--compare-union", action="store_true",
                    help="auto vs medial vs k-means vs components by the union error (issue 21)")
    ap.add_argument("--compare-errors", action="store_true",
                    help="the default method's union eps, the paper's eps and IoU side by side")
    ap.add_argument("--before", default=None,
                    help="with --compare-errors: an older ssv build to compare with")
    ap.add_argument("--before-args", default=None,
                    help="with --compare-errors: options of the 'before' run (e.g. '--no-refine'; "
                         "the same build unless --before is given)")
    ap.add_argument("--after-args", default=None,
                    help="with --compare-errors: options of the main run only (e.g. "
                         "'--organic-edit', against --before-args '' on the same build)")
    ap.add_argument("--set", choices=sorted(SETS), default="cad",
                    help="meshes of --compare-union / --compare-errors when none are given (default cad)")
    ap.add_argument("--out-dir", default=None, help="keep the .ssv.json files here")
    ap.add_argument("--with-gltf", action="store_true", help="also write <out-dir>/<mesh>.glb")
    args, extra = ap.parse_known_args()

    out_dir = args.out_dir or tempfile.mkdtemp(prefix="ssv_table_")
    os.makedirs(out_dir, exist_ok=True)
    if args.compare_kmeans:
        return compare(args, extra, out_dir)
    if args.compare_union:
        return compare_union(args, extra, out_dir)
    if args.compare_errors:
        return compare_errors(args, extra, out_dir)
    iou = "--iou" in extra
    print("| mesh | triangles | SSVs | ε/diag | Hausdorff/diag |%s seconds |" % (" IoU |" if iou else ""))
    print("|---|---:|---:|---:|---:|%s---:|" % ("---:|" if iou else ""))
    failures = 0
    names = args.files or mesh_list(args)
    for name in names:
        path = name if os.path.sep in name else os.path.join(args.meshes, name)
        name = os.path.basename(name)
        out = os.path.join(out_dir, os.path.splitext(name)[0] + ".ssv.json")
        cmd = [args.ssv, "approximate", path, "-o", out, "--json", "--quiet",
               "--method", args.method] + extra
        if args.with_gltf:
            cmd += ["--gltf", os.path.join(out_dir, os.path.splitext(name)[0] + ".glb")]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            failures += 1
            msg = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
            print("| %s | – | – | – | – | FAILED: %s |" % (name, msg))
            continue
        j = json.loads(p.stdout)
        types = j["ssv_types"]
        kinds = "/".join("%d%s" % (types[k], k[0].upper())
                         for k in ("point", "line", "rectangle") if types[k])
        iou_cell = (" %.3f |" % j["iou"]) if iou and j.get("iou") is not None else (" – |" if iou else "")
        print("| %s | %d | %d (%s) | %.3f %% | %.3f %% |%s %.2f |" % (
            os.path.splitext(name)[0], j["triangles"], j["ssvs"], kinds,
            100.0 * j["epsilon_over_diag"], 100.0 * j["hausdorff_over_diag"], iou_cell,
            j["seconds"]))
        sys.stdout.flush()
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
