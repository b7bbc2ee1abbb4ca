#!/bin/sh
# trishake replay --mode run with a table answering (tests/dds/faketable:
# each CommandBlock's FeedbackBlock, err = 1e-6 * actuator, accelerations
# (xddot, yddot) = (1.25, -2)): per record measured.csv (one row per sample),
# and in report.csv and report.json tracking_rms_m and tracking_peak_m (1, 2,
# 3 um), achieved_pga_mps2 (|(1.25, -2)|), target_pga_mps2 (of the commanded
# platform motion), measured_csv, plot_tracking and plot_spectrum (PNGs);
# psa_ratio_min and _max 0.5 for a table
# whose platform moves half as hard as commanded; a feedback block that never came fails
# the record and says so. Without a table: empty fields, no measured.csv.
: "${RCLI_DDS_HARNESS:?}"
. "$RCLI_DDS_HARNESS"
. "$(dirname "$RCLI_DDS_HARNESS")/table.sh"
start_daemon 183

ts synth --seed 9 --duration 5 --dt 0.001 --out "$WORK/run.AT2" 2>/dev/null || fail "synth"
start_answering_table tp --duration 60
timeout 120 "$BIN/trishake" replay --domain "$DOMAIN" --mode run --rate 1000 --out "$WORK/rep" \
  "$WORK/run.AT2" 2>"$WORK/rep.err" || fail "replay (run): exit $?: $(cat "$WORK/rep.err")"
"$TESTBIN/replay_check" "$WORK/rep" 1 >/dev/null || fail "report.json"
rows=$(($(wc -l < "$WORK/rep/01-run/results.csv") - 1))
measured=$(($(wc -l < "$WORK/rep/01-run/measured.csv") - 1))
[ "$rows" -gt 1000 ] && [ "$measured" = "$rows" ] || fail "$measured measured rows, $rows results"
/usr/bin/python3 - "$WORK/rep" <<'PY' || fail "report: see above"
import csv, json, math, sys
d = sys.argv[1]
row = list(csv.DictReader(open(d + "/report.csv", newline="")))[0]
rec = json.load(open(d + "/report.json"))[0]
for j in range(3):
    want = 1e-6 * (j + 1)
    for v in (float(row["tracking_rms%d_m" % (j + 1)]), rec["tracking_rms_m"][j],
              float(row["tracking_peak%d_m" % (j + 1)]), rec["tracking_peak_m"][j]):
        assert abs(v - want) < 1e-15, (j, v, want)
a = math.hypot(1.25, -2)
assert abs(float(row["achieved_pga_mps2"]) - a) < 1e-12 and abs(rec["achieved_pga_mps2"] - a) < 1e-12
# The commanded platform's peak horizontal acceleration, from results.csv.
x, y = [], []
for r in csv.DictReader(open(d + "/01-run/results.csv", newline="")):
    x.append(float(r["x_m"])); y.append(float(r["y_m"]))
rate = 1000.0
t = max(math.hypot((x[i+1] - 2*x[i] + x[i-1]) * rate * rate, (y[i+1] - 2*y[i] + y[i-1]) * rate * rate)
        for i in range(1, len(x) - 1))
assert t > 0.1 and abs(float(row["target_pga_mps2"]) - t) < 1e-9 * t, (row["target_pga_mps2"], t)
assert row["measured_csv"] == "01-run/measured.csv" and rec["measured_csv"] == "01-run/measured.csv"
assert row["pass"] == "true", row["reason"]
for name in ("tracking", "spectrum"):
    rel = "01-run/%s.png" % name
    assert row["plot_" + name] == rel and rec["plot_" + name] == rel, (row["plot_" + name], rec)
    assert open(d + "/" + rel, "rb").read(8) == b"\x89PNG\r\n\x1a\n", rel
print("tracking rms/peak 1, 2, 3 um; achieved %.4f, target %.4f m/s^2" % (a, t))
PY
echo "ok replay run with a table"
stop_table tp

# --format hdf5: measured.h5 beside results.h5, as many rows, named in the
# report; no measured.csv; tracking.png drawn from measured.h5, the same
# picture as the CSV run's (the same commands and errors).
start_answering_table tp --duration 60
timeout 120 "$BIN/trishake" replay --domain "$DOMAIN" --mode run --rate 1000 --format hdf5 \
  --out "$WORK/h5" "$WORK/run.AT2" 2>"$WORK/h5.err" || fail "replay (hdf5): exit $?: $(cat "$WORK/h5.err")"
[ ! -e "$WORK/h5/01-run/measured.csv" ] || fail "measured.csv with --format hdf5"
/usr/bin/python3 - "$WORK/h5" <<'PY' || fail "measured.h5: see above"
import csv, json, sys, h5py
d = sys.argv[1]
row = list(csv.DictReader(open(d + "/report.csv", newline="")))[0]
rec = json.load(open(d + "/report.json"))[0]
assert row["measured_csv"] == "01-run/measured.h5" and rec["measured_csv"] == "01-run/measured.h5", row
with h5py.File(d + "/01-run/results.h5", "r") as r, h5py.File(d + "/01-run/measured.h5", "r") as m:
    n = r["t_s"].shape[0]
    assert n > 1000 and m["t_s"].shape[0] == n and m["rho_cmd_m"].shape == (n, 3), (n, m["t_s"].shape)
    assert m.attrs["program"] == "trishake replay" and int(m.attrs["complete"]) == 1
    assert (m["rho_cmd_m"][:] == r["rho_m"][:]).all(), "rho_cmd is not results.h5's rho"
    assert abs(float(m.attrs["err_peak_m"][1]) - 2e-6) < 1e-15, m.attrs["err_peak_m"]
assert row["pass"] == "true", row["reason"]
assert row["plot_tracking"] == "01-run/tracking.png" and rec["plot_tracking"] == "01-run/tracking.png", row
print("measured.h5: %d rows, rho_cmd = results.h5's rho" % n)
PY
cmp -s "$WORK/h5/01-run/tracking.png" "$WORK/rep/01-run/tracking.png" ||
  fail "tracking.png from measured.h5 differs from the CSV run's"
echo "ok replay run --format hdf5 (tracking.png the CSV run's, byte for byte)"
stop_table tp

# A table whose platform moves half as hard as commanded: the spectra's
# ratio is 0.5 at every period (the achieved acceleration is the commanded
# one, a sample late, times 0.5). The constant acceleration above has its
# own spectrum: ratios, but not 0.5.
grep -q '"psa_ratio_min": [0-9]' "$WORK/rep/report.json" || fail "no psa_ratio_min: $(cat "$WORK/rep/report.json")"
start_answering_table tp --duration 60 --accel-scale 0.5
timeout 120 "$BIN/trishake" replay --domain "$DOMAIN" --mode run --rate 1000 --out "$WORK/half" \
  "$WORK/run.AT2" 2>"$WORK/half.err" || fail "replay (half): exit $?: $(cat "$WORK/half.err")"
/usr/bin/python3 - "$WORK/half" <<'PY' || fail "psa ratios: see above"
import csv, sys
row = list(csv.DictReader(open(sys.argv[1] + "/report.csv", newline="")))[0]
lo, hi = float(row["psa_ratio_min"]), float(row["psa_ratio_max"])
assert 0.49 < lo <= hi < 0.51, (lo, hi)
print("psa_ratio %.4f .. %.4f" % (lo, hi))
PY
stop_table tp

# A block never answered: the record fails, saying so.
start_answering_table tp --duration 60 --skip-block 3
timeout 120 "$BIN/trishake" replay --domain "$DOMAIN" --mode run --rate 1000 --out "$WORK/gap" \
  "$WORK/run.AT2" 2>"$WORK/gap.err"
rc=$?
[ $rc = 3 ] || [ $rc = 6 ] || [ $rc = 1 ] || fail "replay with a gap: exit $rc: $(cat "$WORK/gap.err")"
grep -q 'measured: feedback blocks 3..3 never came' "$WORK/gap.err" || fail "gap not said: $(cat "$WORK/gap.err")"
grep -q ',false,"measured: 1 feedback blocks (200 samples) never came"' "$WORK/gap/report.csv" ||
  fail "gap not in the report: $(cat "$WORK/gap/report.csv")"
echo "ok a gap fails the record (exit $rc)"
stop_table tp

# No table: nothing measured, empty fields.
timeout 120 "$BIN/trishake" replay --domain "$DOMAIN" --mode run --rate 1000 --out "$WORK/none" \
  "$WORK/run.AT2" 2>"$WORK/none.err" || fail "replay without a table: exit $?: $(cat "$WORK/none.err")"
[ ! -e "$WORK/none/01-run/measured.csv" ] || fail "measured.csv without a table"
# 13 of a run's, 2 of a prediction's
sed -n 2p "$WORK/none/report.csv" | grep -q '[^,],,,,,,,,,,,,,,,$' || fail "tracking fields not empty: $(sed -n 2p "$WORK/none/report.csv")"
echo "ok no table"
