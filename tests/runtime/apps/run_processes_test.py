#!/usr/bin/env python3
"""`rapteam run --processes` of the default scenario on loopback, as a user runs it.

Usage: run_processes_test.py RAPTEAM TRANSPORT [GROUP]
       (TRANSPORT: tcp or mqtt; GROUP: run, the default, or stop)

run: 20 steps of the default scenario with the simulator (`rapteam sim`) and one proxy per RAP in
  processes of their own; exits 0 with a summary (--json) and a stored run: one run of 20 steps in
  the store, the city after every step (21 rows, steps 0 to 20), every unit at every step, sane
  figures (a destroyed share in [0, 0.5], messages, plans and allocated roles, the chief
  performing no more tasks than he took), and `rapteam report` shows it; no process of the run is
  left once it exited.
stop: SIGTERM during a run stops every process it started (none is left whose command line names
  the run's folder) and exits 1 saying so; nothing is stored.
mqtt exits 77 (skipped) when mosquitto is not installed. Every wait is bounded.
"""
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

RAPTEAM = sys.argv[1]
TRANSPORT = sys.argv[2]
GROUP = sys.argv[3] if len(sys.argv) > 3 else "run"
RUN_LIMIT = 50.0  # seconds the whole run may take on a loaded machine
SKIP = 77


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def processes_naming(text):
    """PIDs of processes whose command line contains `text` (other than this script)."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmdline = f.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if text in cmdline and "run_processes_test.py" not in cmdline:
            found.append(int(pid))
    return found


def wait_until_gone(text, limit=10.0):
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        if not processes_naming(text):
            return True
        time.sleep(0.05)
    return False


def check_run(work):
    db = os.path.join(work, "runs.db")
    keep = os.path.join(work, "files")
    command = [RAPTEAM, "run", "--processes", "--transport", TRANSPORT, "--steps", "20",
               "--db", db, "--json", "--keep-files", keep]
    started = time.monotonic()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=RUN_LIMIT)
    except subprocess.TimeoutExpired:
        fail(f"the run took more than {RUN_LIMIT} s")
    print(f"run took {time.monotonic() - started:.1f} s", file=sys.stderr)
    if done.returncode != 0:
        fail(f"exit {done.returncode}: {done.stderr[-3000:]}")
    if not wait_until_gone(keep):
        fail(f"processes of the run are left: {processes_naming(keep)}")
    summary = json.loads(done.stdout)
    for key, want in (("steps", 20), ("brigades", 3), ("robots", 1), ("paramedics", 1)):
        if summary[key] != want:
            fail(f"summary {key} = {summary[key]}, expected {want}")
    if not 0.0 <= summary["destroyed_share"] <= 0.5:
        fail(f"destroyed share {summary['destroyed_share']}")
    for key in ("messages", "plans_created", "roles_created", "roles_allocated"):
        if summary[key] <= 0:
            fail(f"summary {key} = {summary[key]}: nothing happened")
    if summary["chief_performed"] > summary["chief_roles"]:
        fail("the chief performed more tasks than he took")
    with sqlite3.connect(db) as con:
        runs = con.execute("SELECT id, steps FROM runs").fetchall()
        if len(runs) != 1 or runs[0][1] != 20 or runs[0][0] != summary["run_id"]:
            fail(f"stored runs {runs}, expected one of 20 steps with id {summary['run_id']}")
        run_id = runs[0][0]
        steps = [s for (s,) in con.execute(
            "SELECT step FROM steps WHERE run_id = ? ORDER BY step", (run_id,))]
        if steps != list(range(21)):
            fail(f"stored steps {steps}")
        units = con.execute("SELECT COUNT(*) FROM unit_states WHERE run_id = ?", (run_id,)).fetchone()[0]
        if units != 21 * 5:
            fail(f"{units} unit rows, expected {21 * 5}")
        events = con.execute("SELECT COUNT(*) FROM role_events WHERE run_id = ?",
                             (run_id,)).fetchone()[0]
        if events == 0:
            fail("no role events stored")
    listed = subprocess.run([RAPTEAM, "report", db], capture_output=True, text=True, timeout=30)
    if listed.returncode != 0 or "run across processes" not in listed.stdout:
        fail(f"rapteam report: exit {listed.returncode}: {listed.stdout[-1000:]}"
             f"{listed.stderr[-1000:]}")
    shown = subprocess.run([RAPTEAM, "report", db, "--run", str(run_id)], capture_output=True,
                           text=True, timeout=30)
    steps_line = [line.split() for line in shown.stdout.splitlines()
                  if line.strip().startswith("steps ")]
    if shown.returncode != 0 or steps_line != [["steps", "20"]]:
        fail(f"rapteam report --run: exit {shown.returncode}: {shown.stdout[-1000:]}"
             f"{shown.stderr[-1000:]}")


def check_stop(work):
    db = os.path.join(work, "runs.db")
    keep = os.path.join(work, "files")
    child = subprocess.Popen(
        [RAPTEAM, "run", "--processes", "--transport", TRANSPORT, "--steps", "2000",
         "--step-seconds", "0.05", "--db", db, "--keep-files", keep],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # Stop it once every process of the run is up: this run, six proxies, the simulator.
        deadline = time.monotonic() + RUN_LIMIT
        while len(processes_naming(keep)) < 8:
            if time.monotonic() > deadline or child.poll() is not None:
                fail(f"the run's processes did not all start: {processes_naming(keep)}")
            time.sleep(0.05)
        child.send_signal(signal.SIGTERM)
        try:
            out, err = child.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            fail("SIGTERM did not stop the run within 30 s")
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    if child.returncode != 1:
        fail(f"exit {child.returncode} after SIGTERM, expected 1: {err[-2000:]}")
    if "SIGTERM" not in err:
        fail(f"the run did not say it was stopped: {err[-2000:]}")
    if not wait_until_gone(keep):
        fail(f"processes of the run are left after SIGTERM: {processes_naming(keep)}")
    if os.path.exists(db):
        with sqlite3.connect(db) as con:
            tables = [t for (t,) in con.execute("SELECT name FROM sqlite_master")]
            if "runs" in tables and con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]:
                fail("a stopped run was stored")


def main():
    if TRANSPORT == "mqtt" and not (shutil.which("mosquitto") or
                                    os.path.exists("/usr/sbin/mosquitto")):
        print("mosquitto is not installed: skipped", file=sys.stderr)
        sys.exit(SKIP)
    work = tempfile.mkdtemp(prefix="rapteam-run-processes-test-")
    try:
        if GROUP == "run":
            check_run(work)
        elif GROUP == "stop":
            check_stop(work)
        else:
            fail(f"unknown group {GROUP}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"run_processes_test {TRANSPORT} {GROUP}: passed")


if __name__ == "__main__":
    main()
