#!/usr/bin/env python3
"""trishake-web's POST /api/abort and table_silent (tests/web/test_abort.sh).

usage: check_abort.py URL readonly REQUEST_ID
       check_abort.py URL abort REQUEST_ID [QUEUED_ID]  (the run running, QUEUED_ID queued)
       check_abort.py URL abort-only REQUEST_ID (the good abort alone)
       check_abort.py URL again REQUEST_ID      (finished: 409)
       check_abort.py URL table-silent TABLE_PID
       check_abort.py URL stalled REQUEST_ID    (the daemon stopped: 504)
"""
import http.client
import json
import os
import signal
import sys
import time
import urllib.error
import urllib.request

url, what, arg = sys.argv[1].rstrip("/"), sys.argv[2], sys.argv[3]
host = url.split("//")[1]


def fail(why):
    print("FAIL: " + why, file=sys.stderr)
    sys.exit(1)


def call(path, method="GET", body=None, headers=None, timeout=15.0):
    req = urllib.request.Request(url + path, method=method, data=body, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.headers.get("Content-Type", ""), r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("Content-Type", ""), e.read()


def jcall(path, **kw):
    code, ctype, body = call(path, **kw)
    if not ctype.startswith("application/json"):
        fail(f"{path}: {code} with Content-Type {ctype!r}: {body[:200]!r}")
    try:
        return code, json.loads(body)
    except ValueError:
        fail(f"{path}: {code}, not JSON: {body[:200]!r}")


JSON = {"Content-Type": "application/json"}


def abort(obj, headers=JSON, raw=None):
    body = raw if raw is not None else json.dumps(obj).encode()
    return jcall("/api/abort", method="POST", body=body, headers=headers)


def chunked(pieces):
    """POST /api/abort with a chunked body (no Content-Length: read as it comes)."""
    h, port = host.split(":")
    conn = http.client.HTTPConnection(h, int(port), timeout=15)
    conn.request("POST", "/api/abort", body=iter(pieces), headers=JSON, encode_chunked=True)
    r = conn.getresponse()
    code, body = r.status, r.read()
    conn.close()
    return code, json.loads(body)


def state_of(bench, rid):
    code, reqs = jcall(f"/api/requests?bench={bench}")
    if code != 200:
        fail(f"/api/requests?bench={bench}: {code}")
    for q in reqs:
        if q["request_id"] == rid:
            return q["state"]
    return None


def wait_state(rid, want, seconds):
    for _ in range(int(seconds * 20)):
        st = state_of("bench-1", rid)
        if st in want:
            return st
        time.sleep(0.05)
    fail(f"{rid}: state {state_of('bench-1', rid)} after {seconds} s, expected one of {want}")


def bench1():
    code, all_ = jcall("/api/benches")
    for b in all_:
        if b["bench"] == "bench-1":
            return b
    fail("no bench-1 in /api/benches")


if what == "readonly":
    code, cfg = jcall("/api/config")
    if code != 200 or cfg != {"abort_enabled": False}:
        fail(f"/api/config of a read-only gateway: {code} {cfg}")
    wait_state(arg, {"RUNNING"}, 10)
    code, o = abort({"bench": "bench-1", "request_id": arg})
    if code != 403 or "--allow-abort" not in o.get("error", ""):
        fail(f"read-only abort: {code} {o}, expected 403 naming --allow-abort")
    if state_of("bench-1", arg) != "RUNNING":
        fail(f"{arg} no longer running after a read-only abort")
    print(f"ok read-only gateway: /api/config {cfg}; POST /api/abort 403: {o['error']}")

elif what in ("abort", "abort-only"):
    code, cfg = jcall("/api/config")
    if code != 200 or cfg != {"abort_enabled": True}:
        fail(f"/api/config of an --allow-abort gateway: {code} {cfg}")
    wait_state(arg, {"RUNNING"}, 10)
    good = {"bench": "bench-1", "request_id": arg}
    bad = [
        ("no Content-Type", 403, lambda: abort(good, headers={})),
        ("text/plain", 403, lambda: abort(good, headers={"Content-Type": "text/plain"})),
        ("a form's type", 403,
         lambda: abort(None, headers={"Content-Type": "application/x-www-form-urlencoded"},
                       raw=b"bench=bench-1&request_id=" + arg.encode())),
        ("another site's Origin", 403,
         lambda: abort(good, headers={**JSON, "Origin": "http://evil.example"})),
        ("a rebound name (DNS rebinding: Origin and Host alike)", 403,
         lambda: abort(good, headers={**JSON, "Origin": "http://evil.example:" + host.split(":")[1],
                                      "Host": "evil.example:" + host.split(":")[1]})),
        ("Origin of another port", 403,
         lambda: abort(good, headers={**JSON, "Origin": "http://127.0.0.1:1"})),
        ("malformed JSON", 400, lambda: abort(None, raw=b'{"bench": "bench-1", ')),
        ("not an object", 400, lambda: abort(["bench-1", arg])),
        ("no request_id", 400, lambda: abort({"bench": "bench-1"})),
        ("request_id a number", 400, lambda: abort({"bench": "bench-1", "request_id": 7})),
        ("an empty bench", 400, lambda: abort({"bench": "", "request_id": arg})),
        ("duplicate keys", 400,
         lambda: abort(None, raw=('{"bench":"bench-1","request_id":"%s","bench":"x"}' % arg).encode())),
        ("unknown bench", 404, lambda: abort({"bench": "bench-9", "request_id": arg})),
        ("unknown request", 404, lambda: abort({"bench": "bench-1", "request_id": "nobody"})),
        ("a 6000-byte chunked body", 413, lambda: chunked([b"{" + b" " * 2999, b" " * 3000])),
        ("a 5000-byte body", 413,
         lambda: abort({"bench": "bench-1", "request_id": arg, "pad": "x" * 5000})),
    ]
    if what == "abort-only":
        bad = []
    for name, want, do in bad:
        code, o = do()
        if code != want or not isinstance(o, dict) or not o.get("error"):
            fail(f"{name}: {code} {o}, expected {want} with an error")
        if state_of("bench-1", arg) != "RUNNING":
            fail(f"{name}: {arg} is no longer running")
        print(f"ok {name}: {code} {o['error']}")
    if len(sys.argv) > 4:
        queued = sys.argv[4]
        wait_state(queued, {"QUEUED"}, 10)
        code, o = abort({"bench": "bench-1", "request_id": queued})
        if code != 200 or o.get("state") != "ABORTED" or not o.get("final"):
            fail(f"the abort of queued {queued}: {code} {o}, expected 200, ABORTED")
        if state_of("bench-1", arg) != "RUNNING":
            fail(f"the abort of queued {queued} stopped {arg}")
        print(f"ok the abort of queued {queued}: 200 {o}; {arg} still RUNNING")
    code, _, _ = call("/api/abort")
    if code != 405:
        fail(f"GET /api/abort: {code}, expected 405")
    t0 = time.monotonic()
    code, o = abort(good, headers={**JSON, "Origin": "http://" + host})
    dt = time.monotonic() - t0
    if code != 200 or o.get("accepted") is not True or o.get("state") != "ABORTED" or not o.get("final"):
        t1 = time.monotonic()
        st = wait_state(arg, {"ABORTED"}, 5)
        fail(f"the abort: {code} {o} in {dt:.2f} s (the lab: {st} {time.monotonic() - t1:.2f} s later), "
             "expected 200, accepted, ABORTED")
    print(f"ok the abort: 200 in {dt:.2f} s: {o}")

elif what == "again":
    code, o = abort({"bench": "bench-1", "request_id": arg})
    if code != 409 or o.get("accepted") is not False or not o.get("error"):
        fail(f"an abort of finished {arg}: {code} {o}, expected 409")
    print(f"ok an abort of finished {arg}: 409 {o['error']} (state {o.get('state')})")

elif what == "table-silent":
    b = bench1()
    if b.get("table_silent") is not False or "table" not in b:
        fail(f"before the kill: table_silent {b.get('table_silent')}, table {'table' in b}")
    os.kill(int(arg), signal.SIGKILL)
    t0 = time.monotonic()
    while time.monotonic() - t0 < 2.0:
        b = bench1()
        if b["table_silent"]:
            break
        time.sleep(0.05)
    dt = time.monotonic() - t0
    if not b["table_silent"]:
        fail("table_silent not true within 2 s of the table's SIGKILL")
    if b["server_silent"]:
        fail("the server is marked silent with its table")
    print(f"ok table_silent {dt:.2f} s after the table's SIGKILL; server_silent false")
elif what == "stalled":
    t0 = time.monotonic()
    code, o = abort({"bench": "bench-1", "request_id": arg})
    dt = time.monotonic() - t0
    if code != 504 or o.get("accepted") is not False or not o.get("error"):
        fail(f"an abort to a stopped daemon: {code} {o}, expected 504")
    if not 4.0 < dt < 8.0:
        fail(f"the 504 came after {dt:.2f} s, expected the abort's timeout (5 s)")
    print(f"ok an abort to a stopped daemon: 504 after {dt:.2f} s: {o['error']}")
else:
    fail("unknown check " + what)
