#!/usr/bin/env python3
"""Smoke test of `rapteam bench allocate --transport memory,tcp,mqtt` (issue 12): a small team
allocates its roles on each transport in one run, and the JSON has every figure the benchmark
reports (wall time, messages per role, peak RSS, the comparison with the in-process run), with
the team over two threads, as `--threads 2` asks. The
figures themselves are not checked: speed is measured, never asserted. MQTT is left out where
Mosquitto is not installed. Bounded: the command has its own time limit, and this one's is 60 s.

usage: bench_allocate_test.py RAPTEAM
"""
import json
import os
import shutil
import subprocess
import sys


def main() -> int:
    rapteam = sys.argv[1]
    transports = ["memory", "tcp"]
    if shutil.which("mosquitto") or os.path.exists("/usr/sbin/mosquitto"):
        transports.append("mqtt")
    # Two groups of proxies on two threads: the pairs across them talk as the pairs within.
    command = [rapteam, "bench", "allocate", "--proxies", "4", "--roles", "20", "--quiet",
               "--threads", "2", "--transport", ",".join(transports)]
    done = subprocess.run(command, capture_output=True, text=True, timeout=60)
    if done.returncode != 0:
        print(f"{' '.join(command)} exited {done.returncode}\n{done.stdout}\n{done.stderr}")
        return 1
    out = json.loads(done.stdout)
    runs = {run["transport"]: run for run in out["runs"]}
    failures = []
    if sorted(runs) != sorted(transports):
        failures.append(f"runs for {sorted(runs)}, expected {sorted(transports)}")
    for name, run in runs.items():
        if "error" in run:
            failures.append(f"{name}: {run['error']}")
            continue
        if run["allocated"] != 20 or run["duplicates"] != 0:
            failures.append(f"{name}: {run['allocated']} allocated, {run['duplicates']} twice")
        for field in ("seconds", "messages", "messages_per_role", "peak_rss_bytes"):
            if field not in run:
                failures.append(f"{name}: no {field}")
        if name != "memory":
            for field in ("frames_per_role", "cold_seconds", "setup_seconds"):
                if field not in run:
                    failures.append(f"{name}: no {field}")
            if not run.get("settled"):
                failures.append(f"{name}: did not settle")
            if run.get("threads") != 2:
                failures.append(f"{name}: ran on {run.get('threads')} threads, asked 2")
        if name == "tcp":
            # The timed round runs on the running team's connections, one per pair of the four
            # proxies, all open before it, none opened by it (unless one broke, which loopback
            # does not do).
            if run.get("connections_open") != 6 or run.get("connections_opened") != 0:
                failures.append(f"tcp: {run.get('connections_open')} connections open before "
                                f"the timed round, {run.get('connections_opened')} opened in it; "
                                "expected 6 and 0")
    if sorted(out.get("wall_time_vs_memory", {})) != sorted(transports):
        failures.append(f"wall_time_vs_memory: {out.get('wall_time_vs_memory')}")
    for failure in failures:
        print(failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
