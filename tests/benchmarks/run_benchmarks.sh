#!/usr/bin/env bash
# One command for the numbers in docs/PERFORMANCE.md. Per round (STRUTT_BENCH_ROUNDS, default 3):
#   (a) strutt_bench_floquet (Google Benchmark): --benchmark_repetitions=10
#       --benchmark_report_aggregates_only=true --benchmark_format=json, pinned with taskset to one
#       core, one process per case; a case during which other processes used the CPUs is retried;
#   (b) the SciPy DOP853 baseline (tests/benchmarks/scipy_dop853.py), bracketed by two re-timings of
#       strutt expm at tol 1e-10, so that the SciPy / strutt ratio compares neighbours in time;
# then, once:
#   (c) the actual spectral-radius error of every benchmarked method/tolerance (strutt-cli floquet
#       against --method reference --tol 1e-13);
#   (d) callgrind instruction count of one expm monodromy at tol 1e-10.
# Prints markdown tables (medians over rounds of the per-round medians) on stdout; raw JSON in
# $STRUTT_BENCH_OUT. Fails (exit 1, message on stderr) if a binary or Python module is missing.
#
# Environment (all optional):
#   STRUTT_BUILD_DIR   build tree with the binaries        (default: <repo>/build/release)
#   STRUTT_BENCH_OUT   where raw JSON/callgrind files go   (default: $STRUTT_BUILD_DIR/bench-results)
#   STRUTT_BENCH_CPU   core to pin to with taskset         (default: 0)
#   STRUTT_BENCH_ROUNDS  full timing rounds                (default: 3)
#   STRUTT_BENCH_REPS  Google Benchmark repetitions        (default: 10)
#   STRUTT_SCIPY_RUNS  timed SciPy runs per variant        (default: 21)
#   STRUTT_BENCH_WAIT_QUIET  seconds to wait for idle CPUs before each timing attempt (default: 60)
#   STRUTT_BENCH_ATTEMPTS    attempts per timing step while other work shows up (default: 5)
#   STRUTT_SKIP_CALLGRIND=1  skip the valgrind step
#   STRUTT_BENCH_FILTER      --benchmark_filter regex      (default: all)
set -euo pipefail

die() { echo "run_benchmarks.sh: error: $*" >&2; exit 1; }

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="${STRUTT_BUILD_DIR:-$repo/build/release}"
out="${STRUTT_BENCH_OUT:-$build/bench-results}"
cpu="${STRUTT_BENCH_CPU:-0}"
rounds="${STRUTT_BENCH_ROUNDS:-3}"
reps="${STRUTT_BENCH_REPS:-10}"
runs="${STRUTT_SCIPY_RUNS:-21}"
filter="${STRUTT_BENCH_FILTER:-.}"
attempts="${STRUTT_BENCH_ATTEMPTS:-5}"
preset=liu-parker-sec5
fm=11.4
control_case='monodromy/expm_1e-10_friction'

bench="$build/tests/benchmarks/strutt_bench_floquet"
cli="$build/app/strutt-cli"
py=/usr/bin/python3
scipy_script="$here/scipy_dop853.py"

[[ -x "$bench" ]] || die "benchmark binary missing: $bench
  build it with: cd $repo && cmake --preset release -DSTRUTT_BUILD_BENCHMARKS=ON && cmake --build build/release"
[[ -x "$cli" ]] || die "strutt-cli missing: $cli (build the release preset with STRUTT_BUILD_CLI=ON)"
[[ -x "$py" ]] || die "$py missing (Debian python3 with numpy and scipy is required)"
"$py" -c 'import numpy, scipy.integrate' 2>/dev/null \
    || die "$py cannot import numpy/scipy (apt-get install python3-numpy python3-scipy)"
[[ -f "$scipy_script" ]] || die "missing $scipy_script"
(( rounds >= 1 )) || die "STRUTT_BENCH_ROUNDS must be >= 1"
"$bench" --benchmark_list_tests=true --benchmark_filter="^${control_case}\$" | grep -q . \
    || die "$bench has no case $control_case (needed for the SciPy ratio)"
mkdir -p "$out" || die "cannot create $out"
rm -rf "$out"/round* "$out"/callgrind.json

pin=()
if command -v taskset >/dev/null 2>&1; then
    pin=(taskset -c "$cpu")
else
    echo "run_benchmarks.sh: taskset not found, running unpinned" >&2
fi

# --- noise control -------------------------------------------------------------------------------
# Percentage of all CPUs busy over one second (/proc/stat).
busy() {
    local a b ta=0 tb=0 i
    read -r -a a < <(grep '^cpu ' /proc/stat)
    sleep 1
    read -r -a b < <(grep '^cpu ' /proc/stat)
    for i in 1 2 3 4 5 6 7 8; do ta=$((ta + a[i])); tb=$((tb + b[i])); done
    local idle=$(( (b[4] + b[5]) - (a[4] + a[5]) )) total=$((tb - ta))
    echo $(( total > 0 ? 100 * (total - idle) / total : 0 ))
}
# Wait up to STRUTT_BENCH_WAIT_QUIET seconds for idle CPUs; print the last busy %.
wait_quiet() {
    local deadline=$((SECONDS + ${STRUTT_BENCH_WAIT_QUIET:-60})) b
    b=$(busy)
    while (( b > 10 && SECONDS < deadline )); do sleep 4; b=$(busy); done
    (( b <= 10 )) || echo "run_benchmarks.sh: WARNING: CPUs ${b}% busy with other work" >&2
    echo "$b"
}
# Background sampler of the busy % while a timing step runs (our own job is 100/nproc %).
sampler_pid=""
start_sampler() { : >"$1"; ( while :; do busy >>"$1"; done ) & sampler_pid=$!; }
stop_sampler() {
    if [[ -n "$sampler_pid" ]]; then
        kill "$sampler_pid" 2>/dev/null || true
        wait "$sampler_pid" 2>/dev/null || true
    fi
    sampler_pid=""
    return 0
}
trap stop_sampler EXIT
# Other work during a step: mean and max of (busy - own share), in % of all CPUs.
others() {
    awk -v own=$((100 / $(nproc))) '{ v = $1 - own; if (v < 0) v = 0; s += v; n++; if (v > m) m = v }
        END { if (n) printf "{\"mean\": %.0f, \"max\": %.0f, \"samples\": %d}", s / n, m, n;
              else printf "{\"mean\": null, \"max\": null, \"samples\": 0}" }' "$1"
}
others_max() { local m; m=$(grep -oE '"max": [0-9]+' <<<"$1" | grep -oE '[0-9]+$' || true); echo "${m:-0}"; }

# timed_step LABEL OUTFILE CMD...: run CMD (stdout to OUTFILE) in a quiet window if one comes;
# up to $attempts tries, keeping the attempt with the least other work (summary in OUTFILE.others).
timed_step() {
    local label="$1" outfile="$2" k o m best=1000
    shift 2
    for ((k = 1; k <= attempts; k++)); do
        wait_quiet >/dev/null
        start_sampler "$outfile.busy"
        "$@" >"$outfile.try" || { stop_sampler; die "$label failed: $* (output in $outfile.try)"; }
        stop_sampler
        o=$(others "$outfile.busy")
        m=$(others_max "$o")
        if (( m < best )); then
            mv "$outfile.try" "$outfile"
            echo "$o" >"$outfile.others"
            best=$m
        fi
        (( m <= 10 )) && break
        echo "   $label: other work up to ${m}% of the CPUs during attempt $k, retrying" >&2
    done
    rm -f "$outfile.try"
    echo "   $label: other work $(cat "$outfile.others")" >&2
}

exact_re() { echo "^$(sed 's/[][\.*^$()+?{}|]/\\&/g' <<<"$1")\$"; }
run_case() {  # run_case NAME OUTFILE
    timed_step "$1" "$2" "${pin[@]}" "$bench" --benchmark_filter="$(exact_re "$1")" \
        --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
        --benchmark_format=json
}

mapfile -t cases < <("$bench" --benchmark_list_tests=true --benchmark_filter="$filter")
(( ${#cases[@]} > 0 )) || die "no benchmark matches filter '$filter'"

# --- timing rounds -------------------------------------------------------------------------------
for ((r = 1; r <= rounds; r++)); do
    rd="$out/round$r"
    mkdir -p "$rd/cases"
    echo "== round $r/$rounds (a) $bench, repetitions $reps, one process per case" >&2
    for i in "${!cases[@]}"; do
        run_case "${cases[$i]}" "$rd/cases/$i.json"
    done
    echo "== round $r/$rounds (b) $scipy_script, $runs runs per variant, between two re-timings" \
         "of $control_case" >&2
    run_case "$control_case" "$rd/control_before.json"
    timed_step "scipy_dop853.py" "$rd/scipy.md" env OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 \
        "${pin[@]}" "$py" "$scipy_script" "$cli" --preset "$preset" --fm "$fm" --runs "$runs" \
        --json "$rd/scipy.json"
    run_case "$control_case" "$rd/control_after.json"
done

# --- (c) actual spectral-radius errors -----------------------------------------------------------
echo "== (c) strutt-cli floquet accuracy checks" >&2
floq() {  # floq FILE method tol [--set ...]
    local f="$1" m="$2" t="$3"
    shift 3
    "$cli" floquet --preset "$preset" --fm "$fm" --method "$m" --tol "$t" "$@" >"$out/$f" \
        || die "strutt-cli floquet --method $m --tol $t $* failed"
}
floq ref_friction.json reference 1e-13
floq ref_frictionless.json reference 1e-13 --set friction.mu=0 --set friction.beta=0
floq chk_friction.json expm 1e-14
for case in expm:1e-6 expm:1e-10 expm:1e-13 peano-baker:1e-6 peano-baker:1e-10 hsu:1e-4 hsu:1e-6 \
            reference:1e-10; do
    floq "acc_${case%%:*}_${case##*:}.json" "${case%%:*}" "${case##*:}"
done
floq acc_expm_1e-10_frictionless.json expm 1e-10 --set friction.mu=0 --set friction.beta=0

# --- (d) callgrind -------------------------------------------------------------------------------
# Inclusive Ir of computeMonodromy divided by its call count. Google Benchmark 1.7 has no
# fixed-iteration flag, so the iteration count is whatever --benchmark_min_time gives; dividing by
# the counted calls makes the result independent of it.
if [[ "${STRUTT_SKIP_CALLGRIND:-0}" == 1 ]]; then
    echo "== (d) callgrind skipped (STRUTT_SKIP_CALLGRIND=1)" >&2
elif ! command -v valgrind >/dev/null 2>&1 || ! command -v callgrind_annotate >/dev/null 2>&1; then
    echo "== (d) callgrind skipped: valgrind/callgrind_annotate not installed" >&2
else
    echo "== (d) valgrind --tool=callgrind, $control_case" >&2
    cg="$out/callgrind.expm_1e-10.out"
    rm -f "$cg"
    valgrind --tool=callgrind --callgrind-out-file="$cg" "$bench" \
        --benchmark_filter="$(exact_re "$control_case")" --benchmark_min_time=0.2 \
        --benchmark_format=json >"$out/callgrind_bench.json" 2>"$out/callgrind.log" \
        || die "valgrind failed (see $out/callgrind.log)"
    # (awk reads to the end: an early exit would SIGPIPE the producer and trip pipefail)
    incl=$(callgrind_annotate --inclusive=yes "$cg" 2>/dev/null \
        | awk '!found && /strutt::computeMonodromy\(/ { gsub(",", "", $1); v = $1; found = 1 }
               END { print v }')
    id=$(awk 'match($0, /^c?fn=\([0-9]+\) strutt::computeMonodromy\(/) && !id {
                  split($0, a, /[()]/); id = a[2] }
              END { print id }' "$cg")
    calls=$(awk -v id="($id)" '
        $0 ~ /^cfn=/ { split($1, a, "="); hit = (a[2] == id); next }
        hit && /^calls=/ { split($1, c, "="); n += c[2]; hit = 0; next }
        { hit = 0 }
        END { print n + 0 }' "$cg")
    [[ -n "$incl" && -n "$id" && "$calls" -gt 0 ]] \
        || die "could not parse $cg (incl='$incl' id='$id' calls='$calls')"
    printf '{"function": "strutt::computeMonodromy", "inclusive_ir": %s, "calls": %s, "ir_per_call": %s}\n' \
        "$incl" "$calls" "$(( incl / calls ))" >"$out/callgrind.json"
fi

{
    echo "{\"commit\": \"$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)\","
    echo " \"dirty_files\": $(git -C "$repo" status --porcelain 2>/dev/null | wc -l),"
    echo " \"bench_binary_mtime\": \"$(date -u -r "$bench" +%FT%TZ)\","
    echo " \"pinned\": \"${pin[*]:-none}\", \"rounds\": $rounds, \"reps\": $reps}"
} >"$out/run.json"

# --- report --------------------------------------------------------------------------------------
"$py" - "$out" <<'EOF'
import glob, json, os, statistics, sys

out = sys.argv[1]
load = lambda *p: json.load(open(os.path.join(out, *p)))
run = load("run.json")
rounds = [os.path.join(out, f"round{r}") for r in range(1, run["rounds"] + 1)]
scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
med = statistics.median


def fmt_t(x_us):
    if x_us != x_us:  # NaN: case not run
        return "-"
    return f"{x_us:.3g} us" if x_us < 1000 else f"{x_us / 1000:.3g} ms"


def aggregates(path):
    """{run_name: {aggregate_name: entry}} of one Google Benchmark JSON, plus other-work info."""
    d = json.load(open(path))
    o = json.load(open(path + ".others"))
    res = {}
    for b in d["benchmarks"]:
        if b.get("run_type") == "aggregate":
            b["others"] = o
            res.setdefault(b["run_name"], {})[b["aggregate_name"]] = b
    return d["context"], res


def us(b, key):
    return b[key] * scale[b["time_unit"]] * 1e6


# per round, per case: medians
per_case = {}   # name -> list over rounds of (wall_us, cpu_us, cv, est, others_max)
order = []
context = None
for rd in rounds:
    files = sorted(glob.glob(os.path.join(rd, "cases", "*.json")),
                   key=lambda f: int(os.path.basename(f).split(".")[0]))
    for f in files:
        ctx, agg = aggregates(f)
        context = context or ctx
        for name, a in agg.items():
            m = a["median"]
            cv = a.get("cv", {}).get("real_time")
            if name not in per_case:
                order.append(name)
            per_case.setdefault(name, []).append(
                (us(m, "real_time"), us(m, "cpu_time"), cv, m.get("monodromy_error"),
                 m["others"]["max"] or 0))

r_ref = {True: load("ref_friction.json")["spectral_radius"],
         False: load("ref_frictionless.json")["spectral_radius"]}
r_chk = load("chk_friction.json")["spectral_radius"]

print(f"commit {run['commit']} ({run['dirty_files']} uncommitted files), benchmark binary built "
      f"{run['bench_binary_mtime']}, pinned: {run['pinned']}, {run['rounds']} rounds x "
      f"{run['reps']} repetitions")
print()
print(f"### strutt_bench_floquet ({context.get('num_cpus')} CPUs, {context.get('mhz_per_cpu')} MHz "
      f"nominal, Google Benchmark library build type '{context.get('library_build_type')}')")
print()
print(f"preset liu-parker-sec5, fm = 11.4, 6-state rotational block; r_ref = {r_ref[True]!r} "
      f"(reference, tol 1e-13); expm at tol 1e-14 differs by {abs(r_chk - r_ref[True]):.1e}")
print()
print("Time per monodromy: median over rounds of each round's median of "
      f"{run['reps']} repetitions; range = min..max of the round medians.")
print()
print("| case | method | tol | median wall | range over rounds | median CPU | CV within round | "
      "est. rel. error of Phi | abs error of r | max other CPU work |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name in order:
    rows = per_case[name]
    walls = [x[0] for x in rows]
    cpus = [x[1] for x in rows]
    cvs = [x[2] for x in rows if x[2] is not None]
    est = rows[0][3]
    method, tol, err = "-", "-", "-"
    parts = name.split("/", 1)[-1].split("_")
    if name.startswith("monodromy/") and len(parts) >= 3:
        method = {"peano": "peano-baker"}.get(parts[0], parts[0])
        tol = parts[2 if parts[0] == "peano" else 1]
        friction = parts[-1] == "friction"
        f = f"acc_{method}_{tol}.json" if friction else f"acc_{method}_{tol}_frictionless.json"
        if os.path.exists(os.path.join(out, f)):
            err = f"{abs(load(f)['spectral_radius'] - r_ref[friction]):.1e}"
    elif name.startswith("floquetCell/"):
        method, tol = name.split("/")[1].split("_")
        method += " (assemble + monodromy + multipliers)"
    elif name == "expm6":
        method = "Eigen 6x6 exp() alone"
    print(f"| {name} | {method} | {tol} | {fmt_t(med(walls))} | {fmt_t(min(walls))}..{fmt_t(max(walls))}"
          f" | {fmt_t(med(cpus))} | {med(cvs) * 100:.1f} % | "
          f"{'-' if est is None else f'{est:.1e}'} | {err} | {max(x[4] for x in rows)}% |")

# SciPy, with the adjacent strutt re-timings
sc = [json.load(open(os.path.join(rd, "scipy.json"))) for rd in rounds]
s0 = sc[0]
ctrl = []
for rd in rounds:
    t = [us(aggregates(os.path.join(rd, f))[1][
        "monodromy/expm_1e-10_friction"]["median"], "real_time")
         for f in ("control_before.json", "control_after.json")]
    ctrl.append(sum(t) / 2)
print()
print(f"### SciPy {s0['scipy']} DOP853 (numpy {s0['numpy']}, Python {s0['python']}), target "
      f"|r - r_ref| <= {s0['target']:g}, atol = 1e-3 rtol, {s0['runs']} runs per round")
print()
print("Ratio: per round, SciPy median / mean of the two strutt expm 1e-10 re-timings right before "
      "and after SciPy (median wall each), then the median over rounds.")
print()
print("| variant | rtol | abs error of r | RHS evals | median wall | range over rounds | "
      "ratio to strutt expm 1e-10 | ratio range |")
print("|---|---|---|---|---|---|---|---|")
for v in s0["variants"]:
    e = s0["variants"][v]
    walls = [s["variants"][v]["median_seconds"] * 1e6 for s in sc]
    ratios = [w / c for w, c in zip(walls, ctrl)]
    rt = f"{e['timed_rtol']:.0e}" + ("" if e["meets_target"] else " (target never met)")
    print(f"| {v} | {rt} | {e['error']:.1e} | {e['nfev']} | {fmt_t(med(walls))} | "
          f"{fmt_t(min(walls))}..{fmt_t(max(walls))} | {med(ratios):.0f}x | "
          f"{min(ratios):.0f}x..{max(ratios):.0f}x |")
print()
print("Per round: strutt expm 1e-10 (table case / re-timings around SciPy), SciPy vectorised:")
print()
print("| round | expm 1e-10 in (a) | before SciPy | after SciPy | SciPy vectorised | ratio |")
print("|---|---|---|---|---|---|")
for k, rd in enumerate(rounds):
    t = [us(aggregates(os.path.join(rd, f))[1]["monodromy/expm_1e-10_friction"]["median"],
            "real_time") for f in ("control_before.json", "control_after.json")]
    a = per_case.get("monodromy/expm_1e-10_friction", [(float("nan"),)] * len(rounds))[k][0]
    w = sc[k]["variants"]["vectorised"]["median_seconds"] * 1e6
    print(f"| {k + 1} | {fmt_t(a)} | {fmt_t(t[0])} | {fmt_t(t[1])} | {fmt_t(w)} | {w / ctrl[k]:.0f}x |")

print()
print("rtol scan (abs error of r, RHS evaluations; deterministic):")
print()
names = list(s0["variants"])
print("| rtol | " + " | ".join(names) + " |")
print("|---|" + "---|" * len(names))
for i, row in enumerate(s0["variants"][names[0]]["scan"]):
    cells = [f"{s0['variants'][v]['scan'][i]['error']:.1e} ({s0['variants'][v]['scan'][i]['nfev']})"
             for v in names]
    print(f"| {row['rtol']:.0e} | " + " | ".join(cells) + " |")

noisy = [n for n in order if max(x[4] for x in per_case[n]) > 10]
for rd in rounds:
    for f in ("scipy.md", "control_before.json", "control_after.json"):
        o = json.load(open(os.path.join(rd, f + ".others")))
        if (o["max"] or 0) > 10:
            noisy.append(f"{os.path.basename(rd)}/{f}")
print()
print("other work on the CPUs while timing (1 s /proc/stat samples): "
      + (f"**noisy: {', '.join(noisy)}**" if noisy else "none above 10% in any step"))

cgf = os.path.join(out, "callgrind.json")
if os.path.exists(cgf):
    cg = json.load(open(cgf))
    print()
    print(f"callgrind, monodromy/expm_1e-10_friction: {cg['ir_per_call']:,} instructions per "
          f"computeMonodromy call ({cg['inclusive_ir']:,} Ir inclusive over {cg['calls']} calls)")
EOF
echo "== raw results in $out" >&2
