#!/bin/sh
# trishake submit --mode run --measured FILE.h5 (issue 17): the measured
# output as HDF5, its format by the file's extension while --out stays CSV,
# against today's daemon and tests/dds/faketable (err = 1e-6 * actuator).
# Read back with h5py: as many rows as the tool says it wrote, rho_cmd bit
# for bit the commands of --out's same samples, t_s = sample / rate_hz,
# units and the stats as attributes. SIGINT mid-run: exit 6, the executed
# part (to rest) kept as the file. Bad input: --measured - with HDF5 is
# refused (exit 2); an unwritable place exits 1 and leaves no file.
. "$(dirname "$0")/harness.sh"
. "$(dirname "$0")/table.sh"
start_daemon 230 --log-level debug
/usr/bin/python3 -c "import h5py" 2>/dev/null || fail "python3-h5py is missing"

start_answering_table tp --duration 40
ts submit --domain "$DOMAIN" --mode run --profile paper-1 --rate 1000 --duration 1 --ramp 0.2 \
  --request-id meash5-1 --out "$WORK/run.csv" --measured "$WORK/m.h5" 2>"$WORK/run.err" ||
  fail "submit --measured m.h5: exit $?: $(cat "$WORK/run.err")"
cat "$WORK/run.err"
n=$(sed -n "s|.*meash5-1: \([0-9]*\) measured samples written to $WORK/m.h5\$|\1|p" "$WORK/run.err")
[ -n "$n" ] || fail "not said: $(cat "$WORK/run.err")"
head -n 1 "$WORK/run.csv" | grep -q '^t_s,x_m,' || fail "--out is not CSV: $(head -c 80 "$WORK/run.csv")"
[ ! -e "$WORK/m.h5.tmp" ] || fail "m.h5.tmp left"
out=$(/usr/bin/python3 - "$WORK/m.h5" "$WORK/run.csv" "$n" <<'PY'
import csv, sys, h5py
path, samples, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
bad = []
with open(samples) as f:
    rows = list(csv.reader(f))[1:]
rho = [[float(r[4]), float(r[5]), float(r[6])] for r in rows]
with h5py.File(path, "r") as h:
    a = h.attrs
    if "trishake measured" not in a["format"]: bad.append("format " + a["format"])
    if a["program"] != "trishake submit": bad.append("program " + a["program"])
    if a["request_id"] != "meash5-1": bad.append("request_id " + a["request_id"])
    rate = float(a["rate_hz"])
    if rate != 1000: bad.append("rate_hz %r" % rate)
    if int(a["n_samples"]) != n: bad.append("n_samples %d, said %d" % (a["n_samples"], n))
    if int(a["complete"]) != 1 or int(a["gap_blocks"]) != 0 or int(a["from_error"]) != 0:
        bad.append("complete/gap_blocks/from_error %d %d %d" % (a["complete"], a["gap_blocks"], a["from_error"]))
    units = {"t_s": "s", "sample": "1", "rho_cmd_m": "m", "rho_m": "m", "err_m": "m",
             "force_N": "N", "tau_ff_N": "N", "rhodot_mps": "m/s", "xddot_mps2": "m/s^2",
             "yddot_mps2": "m/s^2", "thetaddot_radps2": "rad/s^2", "x_m": "m", "y_m": "m",
             "theta_rad": "rad", "late_us": "us"}
    for name, u in units.items():
        if name not in h: bad.append("no dataset " + name); continue
        if h[name].attrs["units"] != u: bad.append(name + " units " + h[name].attrs["units"])
        if h[name].shape[0] != n: bad.append("%s has %d rows" % (name, h[name].shape[0]))
    if bad: print("; ".join(bad)); sys.exit(1)
    k, t, cmd, r, e = h["sample"][:], h["t_s"][:], h["rho_cmd_m"][:], h["rho_m"][:], h["err_m"][:]
    if h["sample"].dtype.kind != "u": bad.append("sample is " + str(h["sample"].dtype))
    if len(rho) != n: bad.append("%d commanded, %d measured" % (len(rho), n))
    peak = 0.0
    for i in range(n):
        s = int(k[i])
        if i and s <= int(k[i - 1]): bad.append("sample %d after %d" % (s, k[i - 1])); break
        if float(t[i]) != s / rate: bad.append("t_s of %d: %r" % (s, t[i])); break
        if [float(x) for x in cmd[i]] != rho[s]: bad.append("rho_cmd of %d: %r vs %r" % (s, list(cmd[i]), rho[s])); break
        if [float(x) for x in e[i]] != [1e-6, 2e-6, 3e-6] and abs(e[i][0] - 1e-6) > 1e-21:
            bad.append("err of %d: %r" % (s, list(e[i]))); break
        peak = max(peak, max(abs(float(x)) for x in e[i]))
    if float(a["err_peak_m"][2]) != peak: bad.append("err_peak_m %r, the rows' %r" % (list(a["err_peak_m"]), peak))
if bad: print("; ".join(bad)); sys.exit(1)
print("%d rows, rho_cmd = --out's rho, t_s = sample / rate" % n)
PY
) || fail "$out"
echo "ok m.h5: $out"

# SIGINT mid-run: the run is aborted and ramps down, the client exits 6;
# what the table executed, the ramp included, is the measured file (it
# ends at rest: the last rho_cmd is 0), and no m.h5.tmp is left.
spawn timeout 40 "$BIN/trishake" submit --domain "$DOMAIN" --mode run --profile paper-1 \
  --rate 1000 --duration 5 --ramp 0.2 --request-id meash5-int --out "$WORK/int.csv" \
  --measured "$WORK/int.h5" 2>"$WORK/int.err"
P=$LAST
wait_for_log "meash5-int REQ_RUNNING" 15 || fail "meash5-int never ran"
sleep 0.5
kill -INT "$P"
expect_exit 6 "$P" "meash5-int after SIGINT"
n=$(sed -n "s|.*meash5-int: \([0-9]*\) measured samples written to $WORK/int.h5\$|\1|p" "$WORK/int.err")
[ -n "$n" ] || fail "interrupted: not said: $(cat "$WORK/int.err")"
[ ! -e "$WORK/int.h5.tmp" ] || fail "interrupted: int.h5.tmp left"
out=$(/usr/bin/python3 - "$WORK/int.h5" "$n" <<'PY'
import sys, h5py
path, n = sys.argv[1], int(sys.argv[2])
with h5py.File(path, "r") as h:
    rows, cmd = h["sample"].shape[0], h["rho_cmd_m"][:]
    if rows != n or int(h.attrs["n_samples"]) != n:
        print("%d rows, n_samples %d, said %d" % (rows, h.attrs["n_samples"], n)); sys.exit(1)
    if not 0 < n < 5000: print("%d rows: the run was not cut short" % n); sys.exit(1)
    last = [abs(float(x)) for x in cmd[-1]]
    if max(last) > 1e-12: print("not at rest at the end: rho_cmd %r" % last); sys.exit(1)
print("%d of 5000 samples, at rest at the end" % n)
PY
) || fail "interrupted: $out"
echo "ok SIGINT: int.h5 $out"
stop_table tp

# HDF5 cannot go to stdout: bad input, before anything is sent.
ts submit --domain "$DOMAIN" --mode run --profile paper-2 --format hdf5 --out "$WORK/s.h5" \
  --measured - >/dev/null 2>"$WORK/u.err"
rc=$?
[ $rc = 2 ] || fail "--measured - --format hdf5: exit $rc: $(cat "$WORK/u.err")"
grep -q -- '--measured -: an HDF5 file cannot go to stdout' "$WORK/u.err" || fail "$(cat "$WORK/u.err")"
[ ! -e "$WORK/s.h5" ] && [ ! -e "$WORK/s.h5.tmp" ] || fail "a samples file after bad input"
echo "ok usage: $(cat "$WORK/u.err")"

# A directory that does not exist: exit 1, said, nothing left.
ts submit --domain "$DOMAIN" --mode run --profile paper-2 --rate 1000 --duration 0.3 --ramp 0.1 \
  --out "$WORK/x.csv" --measured "$WORK/nodir/m.h5" >/dev/null 2>"$WORK/w.err"
rc=$?
[ $rc = 1 ] || fail "unwritable --measured: exit $rc: $(cat "$WORK/w.err")"
grep -q -- "--measured: .*$WORK/nodir/m.h5" "$WORK/w.err" || fail "not said: $(cat "$WORK/w.err")"
[ ! -e "$WORK/x.csv" ] && [ ! -e "$WORK/x.csv.tmp" ] || fail "a samples file left"
echo "ok unwritable: $(cat "$WORK/w.err")"
