#!/usr/bin/env python3
"""trishake-web's JSON endpoints against `trishake status --json --long`,
and its answers to bad requests (tests/web/test_api.sh runs it).

usage: check_api.py URL STATUS_JSON REQUEST_ID WEB_PID
"""
import json
import socket
import sys
import time
import urllib.error
import urllib.request

url, status_path, request_id, web_pid = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
host, port = url.split("//")[1].rstrip("/").split(":")
port = int(port)


def fail(why):
    print("FAIL: " + why, file=sys.stderr)
    sys.exit(1)


def get(path, method="GET", timeout=5.0):
    req = urllib.request.Request(url.rstrip("/") + path, method=method)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.headers.get("Content-Type", ""), r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("Content-Type", ""), e.read()


def rss_kb():
    with open(f"/proc/{web_pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    fail("no VmRSS")


# Every field status --json --long gives of bench-1 is the gateway's too.
status = {o["bench"]: o for o in json.load(open(status_path))}
code, ctype, body = get("/api/benches")
if code != 200 or not ctype.startswith("application/json"):
    fail(f"/api/benches: {code} {ctype}")
web = {o["bench"]: o for o in json.loads(body)}
if set(status) - set(web):
    fail(f"benches of status --json not served: {set(status) - set(web)}")
volatile = {"requests", "state"}  # what may change between the two looks
for bench, want in status.items():
    got = web[bench]
    for key, value in want.items():
        if key in volatile:
            continue
        if key not in got:
            fail(f"{bench}: no {key!r} in /api/benches")
        if got[key] != value:
            fail(f"{bench}: {key!r} is {got[key]!r}, status --json says {value!r}")
    for key in ("state", "requests", "server_silent", "live", "state_age_s"):
        if key not in got:
            fail(f"{bench}: no {key!r}")
    if got["server_silent"]:
        fail(f"{bench}: a live server taken for silent")
    if got["live"]["rho_m"] is None or len(got["live"]["rho_m"]) != 3:
        fail(f"{bench}: no live rho")
print(f"ok /api/benches: {len(status)} bench(es), every field of status --json --long equal")

# The request the test submitted, as trishake status --request says.
code, _, body = get("/api/requests?bench=bench-1")
if code != 200:
    fail(f"/api/requests: {code}")
reqs = json.loads(body)
mine = [r for r in reqs if r["request_id"] == request_id]
if not mine:
    fail(f"request {request_id} not in /api/requests: {[r['request_id'] for r in reqs]}")
r = mine[0]
if r["state"] != "DONE" or r["reason"] != "NONE" or not r["final"]:
    fail(f"request {request_id}: {r['state']} {r['reason']}")
if r["samples_done"] != r["samples_total"] or r["samples_total"] <= 0:
    fail(f"request {request_id}: {r['samples_done']}/{r['samples_total']}")
if r["summary"] is None or r["summary"]["n_samples"] != r["samples_total"]:
    fail(f"request {request_id}: summary {r['summary']}")
print(f"ok /api/requests: {request_id} DONE {r['samples_done']}/{r['samples_total']}, summary present")

# Bad requests: a clear status, and the gateway answers the next one.
for path, method, want in [("/nope", "GET", 404), ("/api/requests", "GET", 400),
                           ("/api/requests?bench=", "GET", 400),
                           ("/api/requests?bench=no-such-bench", "GET", 404),
                           ("/api/benches", "POST", 405), ("/../../etc/passwd", "GET", 404),
                           ("/index.html%00.js", "GET", 404)]:
    code, ctype, body = get(path, method)
    if code != want:
        fail(f"{method} {path}: {code}, expected {want}")
    if "error" not in json.loads(body):
        fail(f"{method} {path}: no error in {body!r}")
print("ok bad paths and methods: 404, 400, 405 with a JSON error")


def get_as(path, host_header):
    req = urllib.request.Request(url.rstrip("/") + path, headers={"Host": host_header})
    try:
        with urllib.request.urlopen(req, timeout=5.0) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


# DNS rebinding: a page under a name the gateway does not know is refused
# (the gateway runs with --allow-host bench-pc.lab); IP addresses,
# localhost and the allowed name work; a Host that names no host is 400.
for name, want in [(f"evil.example:{port}", 403), ("evil.example", 403),
                   (f"localhost.evil.example:{port}", 403), (f"127.0.0.1.evil.example:{port}", 403),
                   (f"bench-pc.lab.evil.example:{port}", 403),
                   (f"evil@127.0.0.1:{port}", 400), (f"127.0.0.1:{port}/x", 400), ("[::1", 400),
                   (f"127.0.0.1:{port}", 200), (f"[::1]:{port}", 200), (f"localhost:{port}", 200),
                   (f"LocalHost:{port}", 200), (f"ui.localhost:{port}", 200),
                   (f"bench-pc.lab:{port}", 200), (f"BENCH-PC.lab:{port}", 200)]:
    for path in ["/api/benches", "/"]:
        code, body = get_as(path, name)
        if code != want:
            fail(f"GET {path} with Host {name}: {code}, expected {want}: {body[:200]!r}")
        if want == 403 and b"--allow-host" not in body:
            fail(f"Host {name}: 403 without naming --allow-host: {body[:200]!r}")
print("ok the Host guard: other names 403, malformed 400; IP addresses, localhost and "
      "--allow-host bench-pc.lab answered")


def raw(data, timeout=5.0):
    s = socket.create_connection((host, port), timeout=timeout)
    s.sendall(data)
    out = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            out += chunk
            if b"\r\n\r\n" in out:
                break
    except (socket.timeout, ConnectionResetError):
        pass
    s.close()
    return out


huge = b"GET /api/requests?bench=" + b"x" * 200_000 + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
try:
    answer = raw(huge)
except (BrokenPipeError, ConnectionResetError):
    answer = b"(closed)"
first = answer.split(b"\r\n", 1)[0]
if not (first.startswith(b"HTTP/1.1 414") or first.startswith(b"HTTP/1.1 431") or
        first.startswith(b"HTTP/1.1 400") or answer == b"(closed)" or answer == b""):
    fail(f"a 200 kB query string: {first!r}")
for bad in [b"GET /api/benches HTTP/1.1\r\nHost\r\n\r\n", b"\x00\x01\x02garbage\r\n\r\n",
            b"GET " + b"/" * 70000 + b" HTTP/1.1\r\n\r\n"]:
    try:
        answer = raw(bad)
    except (BrokenPipeError, ConnectionResetError):
        answer = b""
    if answer.startswith(b"HTTP/1.1 200"):
        fail(f"malformed request answered 200: {bad[:40]!r}")
code, _, _ = get("/api/benches")
if code != 200:
    fail(f"after malformed requests: {code}")
print(f"ok a huge query string ({first.decode(errors='replace') or 'closed'}) and malformed requests refused; "
      "the next request answered")

# Hundreds of slow and half-open connections: the others are still answered,
# and memory stays bounded.
rss0 = rss_kb()
held = []
for i in range(300):
    s = socket.create_connection((host, port), timeout=5)
    if i % 2:
        s.sendall(b"GET /api/benches HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ")  # never finished
    held.append(s)
t0 = time.monotonic()
code, _, _ = get("/api/benches", timeout=10)
dt = time.monotonic() - t0
if code != 200:
    fail(f"with 300 slow connections open: {code}")
rss1 = rss_kb()
for s in held:
    s.close()
print(f"ok 300 slow or half-open connections: another answered in {dt * 1e3:.0f} ms; "
      f"RSS {rss0} kB -> {rss1} kB")
if rss1 - rss0 > 128 * 1024:
    fail(f"300 connections cost {rss1 - rss0} kB")
