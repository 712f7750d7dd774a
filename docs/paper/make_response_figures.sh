#!/usr/bin/env bash
# Regenerates the dynamic-response figures of Liu & Parker from the built-in presets:
#   Fig. 6  - linear transients of the Sec. 5 example (eps = 0.1, mu = beta = zeta = 0) at the six
#             mesh frequencies of the caption, each with the growth envelope exp(sigma t) of the
#             Floquet exponent the engine computes, and a table comparing the growth rate measured
#             on the transient with sigma (fig6-growth.csv).
#   Fig. 12a - (when strutt-cli has the sweep command) decreasing speed sweeps of the Table 1
#             preset with contact loss: mu = 0; mu = 0.1, beta = 0.05; mu = 0.1, beta = 0.
# Usage: docs/paper/make_response_figures.sh [path/to/strutt-cli]  (default build/release/app/strutt-cli)
# Needs /usr/bin/python3 (standard library only) for the post-processing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${1:-"$here/../../build/release/app/strutt-cli"}
[ -x "$cli" ] || { echo "strutt-cli not found at $cli (build first: cmake --build --preset release)" >&2; exit 1; }
py=/usr/bin/python3
out=$here

# ---- Fig. 6 -------------------------------------------------------------------------------
fig6=(--preset liu-parker-sec5 --set mesh.epsilon=0.1 --set friction.mu=0 --set friction.beta=0
      --set damping.zeta=0)
echo "panel,fm,periods,floquet_exponent,verdict,error_estimate,measured_growth_rate" > "$out/fig6-growth.csv"
panel() {
  local tag=$1 fm=$2 periods=$3
  local json
  json=$("$cli" floquet "${fig6[@]}" --fm "$fm")
  "$cli" response "${fig6[@]}" --fm "$fm" --periods "$periods" --linear --du 1e-3 \
    --samples-per-period 20 --csv "$out/fig6$tag-response.csv" > /dev/null
  # Envelope and measured growth rate: least-squares slope of ln(max |u| per mesh period) over
  # the second half of the run (the dominant Floquet solution has taken over by then).
  FIG6_JSON=$json $py - "$out/fig6$tag-response.csv" "$out/fig6$tag.csv" "$tag" "$fm" "$periods" \
    >> "$out/fig6-growth.csv" <<'PYEOF'
import csv, json, math, os, sys
src, dst, tag, fm, periods = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
d = json.loads(os.environ["FIG6_JSON"])
sigma = d["floquet_exponent"]
rows = list(csv.DictReader(open(src)))
t = [float(r["t"]) for r in rows]
u = [float(r["u"]) for r in rows]
T = 1.0 / fm
peaks = {}
for ti, ui in zip(t, u):
    k = int(ti / T + 1e-9)
    peaks[k] = max(peaks.get(k, 0.0), abs(ui))
ks = sorted(peaks)[len(peaks) // 2:-1]
xs = [k * T for k in ks]
ys = [math.log(peaks[k]) for k in ks]
n = len(xs); mx = sum(xs) / n; my = sum(ys) / n
slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
tail = max(abs(v) for ti, v in zip(t, u) if ti >= t[-1] - 5 * T)
with open(dst, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["t", "value", "series"])
    for ti, ui in zip(t, u):
        w.writerow([repr(ti), repr(ui), "u"])
    for ti in t[:: max(1, len(t) // 400)]:
        env = tail * math.exp(sigma * (ti - t[-1]))
        w.writerow([repr(ti), repr(env), "envelope +exp(sigma t)"])
        w.writerow([repr(ti), repr(-env), "envelope -exp(sigma t)"])
print(f"{tag},{fm},{periods},{sigma!r},{d['verdict']},{d['error_estimate']!r},{slope!r}")
PYEOF
  "$cli" plot --csv "$out/fig6$tag.csv" --x t --y value --group series \
    --title "Fig. 6$tag: fm = $fm, eps = 0.1 (sigma = $(printf '%.4g' "$(echo "$json" | $py -c 'import json,sys; print(json.load(sys.stdin)["floquet_exponent"])')"))" \
    --png "$out/fig6$tag.png"
  rm -f "$out/fig6$tag-response.csv"
  echo "fig6$tag: fm = $fm, $(tail -n 1 "$out/fig6-growth.csv")"
}
panel a 11.2 300
panel b 11.6 300
panel c 11.1 300
panel d 11.7 300
panel e 7.25 600
panel f 7.79 600
panel g 11.4 150   # not in the paper: the middle of the 2f3 tongue, for scale

# ---- Fig. 12a -----------------------------------------------------------------------------
if "$cli" --help 2>/dev/null | grep -q '^ *sweep'; then
  sweep() {
    local name=$1; shift
    "$cli" sweep --preset liu-parker-table1 "$@" --fm 1500:2500:201 --direction down \
      --csv "$out/$name.csv" > "$out/$name-summary.json"
    echo "$name: $(($(wc -l < "$out/$name.csv") - 1)) speeds"
  }
  sweep fig12a-mu0 --set friction.mu=0 --set friction.beta=0
  sweep fig12a-mu01-beta005 --set friction.mu=0.1 --set friction.beta=0.05
  sweep fig12a-mu01-beta0 --set friction.mu=0.1 --set friction.beta=0
  $py - "$out" <<'PYEOF'
import csv, sys, os
out = sys.argv[1]
with open(os.path.join(out, "fig12a.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["fm", "u_rms", "case"])
    for name, label in [("fig12a-mu0", "mu = 0"), ("fig12a-mu01-beta005", "mu = 0.1, beta = 0.05"),
                        ("fig12a-mu01-beta0", "mu = 0.1, beta = 0")]:
        for r in csv.DictReader(open(os.path.join(out, name + ".csv"))):
            w.writerow([r["fm"], r["u_rms"], label])
PYEOF
  "$cli" plot --csv "$out/fig12a.csv" --x fm --y u_rms --group case --logy \
    --title "Fig. 12a: RMS DTE, decreasing speed sweep (Table 1 preset)" --png "$out/fig12a.png"
else
  echo "fig12a: skipped (this strutt-cli has no sweep command)"
fi
