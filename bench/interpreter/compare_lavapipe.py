#!/usr/bin/env python3
"""The reference interpreter against lavapipe on the same 1024x1024 scenes, in one run.

For each round, each scene of bench/interpreter/scenes and each profile, in turn: lavapipe
draws the scene (`ps1x run --backend vulkan --repeat N --json`, timing_ms.median: the GPU
timestamps around the draw), then ps1x_bench_interp times interp::Run with the simple and the
tiled executor on all cores (BM_Scene, the inputs evaluated before the timing, r0 written as
float RGBA and as RGBA8 codes), and the tiled executor writing the RGBA8 codes and discard
flags only (BM_SceneCodes, Options::write_color off: what lavapipe's draw writes). The rounds
interleave the three measurements so that a change in the machine's load hits all of them;
the report gives each figure's median over the rounds and the spread (min-max) of the ratios.

  bench/interpreter/compare_lavapipe.py [--build build] [--rounds 5] [--repeat 20]
      [--threads 2] [--out bench/results/interpreter]
"""
import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys

SCENES = ["arith", "texture", "ps14"]
PROFILES = ["fixed8", "float"]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lavapipe_mpix(ps1x, scene, profile, repeat, env):
    out = subprocess.run(
        [ps1x, "run", scene, "--backend", "vulkan", "--precision", profile, "--repeat",
         str(repeat), "--json"], check=True, capture_output=True, text=True, env=env).stdout
    run = json.loads(out)
    ms = run["timing_ms"]["median"]
    w, h = run["size"]
    return w * h / 1e6 / (ms / 1e3)


def interp_mpix(bench, name, profile, threads, min_time):
    flt = "^BM_Scene(Codes)?/%s/%s/threads:%d/" % (name, profile, threads)
    out = subprocess.run(
        [bench, "--benchmark_filter=" + flt, "--benchmark_format=json",
         "--benchmark_min_time=%g" % min_time], check=True, capture_output=True,
        text=True).stdout
    rates = {}
    for b in json.loads(out)["benchmarks"]:
        engine = "tiled" if "/tiled" in b["name"] else "simple"
        if b["name"].startswith("BM_SceneCodes/"):
            engine = "tiled_codes"
        rates[engine] = b["Mpix/s"]
    return rates


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=20, help="lavapipe draws per measurement")
    ap.add_argument("--threads", type=int, default=2, help="interpreter threads")
    ap.add_argument("--min-time", type=float, default=0.5, help="seconds per interpreter figure")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench/results/interpreter"))
    a = ap.parse_args()
    ps1x = os.path.join(a.build, "runtime/cli/ps1x")
    bench = os.path.join(a.build, "bench/interpreter/ps1x_bench_interp")
    env = dict(os.environ)
    env.setdefault("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
    env.setdefault("MESA_SHADER_CACHE_DISABLE", "true")
    load_before = os.getloadavg()
    samples = {(s, p): [] for s in SCENES for p in PROFILES}
    for r in range(a.rounds):
        for s in SCENES:
            path = os.path.join(ROOT, "bench/interpreter/scenes", s + ".json")
            for p in PROFILES:
                lav = lavapipe_mpix(ps1x, path, p, a.repeat, env)
                rates = interp_mpix(bench, s, p, a.threads, a.min_time)
                samples[(s, p)].append({"lavapipe": lav, **rates})
                print("round %d %-8s %-7s lavapipe %7.1f  tiled %7.1f  tiled codes only %7.1f  "
                      "simple %6.1f Mpix/s" % (r + 1, s, p, lav, rates["tiled"],
                                               rates["tiled_codes"], rates["simple"]),
                      file=sys.stderr)
    load_after = os.getloadavg()

    rows = []
    for (s, p), xs in samples.items():
        ratio = [x["tiled"] / x["lavapipe"] for x in xs]
        codes_ratio = [x["tiled_codes"] / x["lavapipe"] for x in xs]
        old_ratio = [x["simple"] / x["lavapipe"] for x in xs]
        speedup = [x["tiled"] / x["simple"] for x in xs]
        rows.append({
            "scene": s, "profile": p,
            "lavapipe_mpix_s": statistics.median(x["lavapipe"] for x in xs),
            "tiled_mpix_s": statistics.median(x["tiled"] for x in xs),
            "tiled_codes_mpix_s": statistics.median(x["tiled_codes"] for x in xs),
            "simple_mpix_s": statistics.median(x["simple"] for x in xs),
            "tiled_over_lavapipe": {"median": statistics.median(ratio), "min": min(ratio),
                                    "max": max(ratio)},
            "tiled_codes_over_lavapipe": {"median": statistics.median(codes_ratio),
                                          "min": min(codes_ratio), "max": max(codes_ratio)},
            "simple_over_lavapipe": {"median": statistics.median(old_ratio),
                                     "min": min(old_ratio), "max": max(old_ratio)},
            "tiled_over_simple": {"median": statistics.median(speedup), "min": min(speedup),
                                  "max": max(speedup)},
            "rounds": xs,
        })
    report = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": " ".join([os.path.relpath(sys.argv[0], ROOT)] + sys.argv[1:]),
        "cpus": os.cpu_count(), "interpreter_threads": a.threads, "rounds": a.rounds,
        "lavapipe_repeat": a.repeat,
        "load_average_before": load_before, "load_average_after": load_after,
        "results": rows,
    }
    with open(a.out + ".json", "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    lines = [
        "# Reference interpreter vs lavapipe (1024x1024)",
        "",
        "Made by `%s` on %s. %d CPUs; interpreter on %d threads, lavapipe on its default "
        "threads; %d interleaved rounds, lavapipe %d draws per round (median of the GPU "
        "timestamps), the interpreter `interp::Run` alone (Google Benchmark, real time). "
        "*tiled*: r0 written as float RGBA and as RGBA8 codes (BM_Scene); *tiled, codes "
        "only*: the RGBA8 codes and discard flags alone, `Options::write_color` off "
        "(BM_SceneCodes), which is what lavapipe's draw writes (an RGBA8 image). "
        "Load average (1, 5, 15 min) before: %s, after: %s." %
        (report["command"], report["date"], report["cpus"], a.threads, a.rounds, a.repeat,
         ", ".join("%.2f" % x for x in load_before), ", ".join("%.2f" % x for x in load_after)),
        "",
        "| scene | profile | lavapipe Mpix/s | tiled Mpix/s | tiled, codes only Mpix/s | "
        "simple Mpix/s | tiled / lavapipe (min-max) | tiled, codes only / lavapipe (min-max) | "
        "simple / lavapipe | tiled / simple |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        t, o, sp = row["tiled_over_lavapipe"], row["simple_over_lavapipe"], row["tiled_over_simple"]
        c = row["tiled_codes_over_lavapipe"]
        lines.append("| %s | %s | %.1f | %.1f | %.1f | %.1f | %.2f (%.2f-%.2f) | "
                     "%.2f (%.2f-%.2f) | %.3f | %.1f |" %
                     (row["scene"], row["profile"], row["lavapipe_mpix_s"], row["tiled_mpix_s"],
                      row["tiled_codes_mpix_s"], row["simple_mpix_s"], t["median"], t["min"],
                      t["max"], c["median"], c["min"], c["max"], o["median"], sp["median"]))
    with open(a.out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
