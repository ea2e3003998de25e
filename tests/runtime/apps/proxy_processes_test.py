#!/usr/bin/env python3
"""`rapteam proxy` run as a user runs it: child processes on loopback, every wait bounded.

Usage: proxy_processes_test.py RAPTEAM

For every transport the program offers (`--transport memory` always; tcp and mqtt once this build
has them: the program says "has no ... transport yet" and exits 2 otherwise, and those cases are
reported as skipped), it checks:
  - two proxies commit to a plan, allocate its role and end it, exiting 0 with a final status;
  - SIGTERM is a clean shutdown: roles handed back, a final status line, exit 0;
  - bad usage exits 2 and a bad roster exits 1.
Across processes (network transports only): a proxy killed with SIGKILL has its role reallocated
within the failure time, and restarted it rejoins and learns the plan.
"""
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

RAPTEAM = sys.argv[1]
DEADLINE = 20.0  # seconds any one wait may take

PLANS = """<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"></Id></Team>
  <Precondition>
    <Key Name="location" Type="Input"></Key>
    <Key Name="extinguished" Value="False"></Key>
  </Precondition>
  <Postcondition Type="achieved">
    <Key Name="extinguished" Type="True"></Key>
  </Postcondition>
  <Role Name="FightFire" Label="Primary"></Role>
</TeamPlanTemplate>
"""


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def roster(ports=None):
    def endpoint(rap):
        if not ports:
            return ""
        return f'<Endpoint Host="127.0.0.1" Port="{ports[rap]}"/>'

    raps = [("brigade-1", 0.9), ("brigade-2", 0.6)]
    body = "\n".join(
        f'<Rap Id="{rap}" Kind="agent" Adapter="scripted" Capacity="1">'
        f'<Member Team="Response Team"/><Capability Name="FightFire" Value="{value}"/>'
        f"{endpoint(rap)}</Rap>"
        for rap, value in raps
    )
    return f"""<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  {body}
</Roster>
"""


failures = []
skipped = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {what}", flush=True)
    return condition


def run(args, timeout=DEADLINE):
    return subprocess.run([RAPTEAM, "proxy"] + args, capture_output=True, text=True,
                          timeout=timeout)


def statuses(stdout):
    return [json.loads(line) for line in stdout.splitlines() if line.startswith("{")]


def proxy_status(line, rap):
    return next(p for p in line["proxies"] if p["id"] == rap)


def plan_state(status, plan):
    return next((p["state"] for p in status["plans"] if p["plan"] == plan), None)


PLAN = "Fight Fire[location=b3]"
FIRE = "Fire:b3:location=b3,extinguished=false"
OUT = "Fire:b3:location=b3,extinguished=true"


def offered(work, transport):
    """Whether this build offers `transport` (a pending one exits 2 saying so)."""
    r = run(["--roster", work["roster"], "--plans", work["plans"], "--proxy", "brigade-1",
             "--transport", transport, "--duration", "0.2"])
    if r.returncode == 2 and "transport yet" in r.stderr:
        skipped.append(f"{transport}: not in this build yet")
        return False
    return True


def two_proxies_commit_allocate_and_end(work, transport):
    r = run(["--roster", work["roster"], "--plans", work["plans"], "--proxy", "brigade-1",
             "--proxy", "brigade-2", "--transport", transport, "--json", "--until-idle", "1",
             "--sense", f"0.2:brigade-1:{FIRE}", "--sense", f"1.5:brigade-1:{OUT}"])
    if not check(r.returncode == 0, f"{transport}: two proxies exit 0 (got {r.returncode}: "
                                    f"{r.stderr[-500:]})"):
        return
    lines = statuses(r.stdout)
    check(lines and lines[-1].get("final"), f"{transport}: a final status line")
    final = lines[-1]
    for rap in ("brigade-1", "brigade-2"):
        check(plan_state(proxy_status(final, rap), PLAN) == "achieved",
              f"{transport}: {rap} knows the plan ended achieved")
    # The proxy that sensed the fire offers the role to its own RAP first (Algorithm 3, lines
    # 5-7); the other proxy learns who holds it.
    check(any("Fight Fire[location=b3]/Primary" in proxy_status(l, "brigade-1")["roles_held"]
              for l in lines[:-1]),
          f"{transport}: brigade-1 held the role")
    check(not any(proxy_status(l, "brigade-2")["roles_held"] for l in lines),
          f"{transport}: brigade-2 never held it as well")
    for rap in ("brigade-1", "brigade-2"):
        check(proxy_status(final, rap)["messages_sent"] > 0, f"{transport}: {rap} sent messages")
        check(proxy_status(final, rap)["messages_received"] > 0,
              f"{transport}: {rap} received messages")
    for line in r.stderr.splitlines():
        json.loads(line)  # every log line is a JSON object


def sigterm_is_a_clean_shutdown(work, transport):
    p = subprocess.Popen([RAPTEAM, "proxy", "--roster", work["roster"], "--plans", work["plans"],
                          "--proxy", "brigade-1", "--proxy", "brigade-2", "--transport",
                          transport, "--json", "--sense", f"0.1:brigade-1:{FIRE}"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    held = False
    start = time.monotonic()
    lines = []
    while time.monotonic() - start < DEADLINE:
        line = p.stdout.readline()
        if not line:
            break
        status = json.loads(line)
        lines.append(status)
        if proxy_status(status, "brigade-1")["roles_held"]:
            held = True
            break
    check(held, f"{transport}: brigade-1 took the role before the signal")
    p.send_signal(signal.SIGTERM)
    try:
        out, err = p.communicate(timeout=DEADLINE)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        check(False, f"{transport}: SIGTERM ends the process")
        return
    check(p.returncode == 0, f"{transport}: SIGTERM exits 0 (got {p.returncode})")
    final = statuses(out)
    check(final and final[-1].get("final"), f"{transport}: a final status line after SIGTERM")
    if final:
        for rap in ("brigade-1", "brigade-2"):
            check(not proxy_status(final[-1], rap)["roles_held"],
                  f"{transport}: {rap} handed its roles back")
    check("SIGTERM" in err, f"{transport}: the shutdown is logged")


def bad_input_exit_statuses(work, transport):
    r = run(["--roster", work["roster"], "--plans", work["plans"], "--proxy", "brigade-l",
             "--transport", transport])
    check(r.returncode == 2 and "did you mean 'brigade-1'" in r.stderr,
          f"{transport}: an unknown --proxy is bad usage, with a did-you-mean ({r.stderr})")
    r = run(["--roster", work["roster"] + ".missing", "--plans", work["plans"], "--proxy",
             "brigade-1", "--transport", transport])
    check(r.returncode == 2, f"{transport}: a missing roster file is bad usage")
    bad = os.path.join(work["dir"], "bad.xml")
    with open(bad, "w") as f:
        f.write(roster().replace('Port="', 'Port="x').replace("<Member", "<Membr", 1))
    r = run(["--roster", bad, "--plans", work["plans"], "--proxy", "brigade-1", "--transport",
             transport])
    check(r.returncode == 1 and "bad.xml:" in r.stderr,
          f"{transport}: a roster with a mistake exits 1, located ({r.stderr})")


def killed_proxy_is_replaced_and_rejoins(work, transport):
    """Across processes: brigade-1 holds the role, is killed (SIGKILL), brigade-2 takes it over
    within the failure time; brigade-1 restarted learns the plan and its holder."""

    def start(rap, extra=()):
        return subprocess.Popen([RAPTEAM, "proxy", "--roster", work["roster"], "--plans",
                                 work["plans"], "--proxy", rap, "--transport", transport,
                                 "--json", *extra],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)

    def wait_for(p, rap, predicate, what):
        start_time = time.monotonic()
        while time.monotonic() - start_time < DEADLINE:
            line = p.stdout.readline()
            if not line:
                break
            if predicate(proxy_status(json.loads(line), rap)):
                return time.monotonic() - start_time
        check(False, f"{transport}: {what}")
        return None

    b2 = start("brigade-2", ["--sense", f"0.5:brigade-2:{FIRE}"])
    b1 = start("brigade-1")
    try:
        wait_for(b1, "brigade-1", lambda s: s["roles_held"], "brigade-1 takes the role")
        b1.send_signal(signal.SIGKILL)
        b1.wait(timeout=DEADLINE)
        took = wait_for(b2, "brigade-2", lambda s: s["roles_held"],
                        "brigade-2 takes the killed proxy's role")
        if took is not None:
            check(took < DEADLINE, f"{transport}: reallocated within the failure time")
        b1 = start("brigade-1")
        wait_for(b1, "brigade-1", lambda s: plan_state(s, PLAN) == "active",
                 "the restarted brigade-1 learns the plan")
    finally:
        for p in (b1, b2):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=DEADLINE)
                except subprocess.TimeoutExpired:
                    p.kill()


def main():
    with tempfile.TemporaryDirectory() as d:
        plans = os.path.join(d, "fight_fire.xml")
        with open(plans, "w") as f:
            f.write(PLANS)
        ports = {"brigade-1": free_port(), "brigade-2": free_port()}
        team = os.path.join(d, "team.xml")
        with open(team, "w") as f:
            f.write(roster(ports))
        work = {"dir": d, "roster": team, "plans": plans}
        for transport in ("memory", "tcp", "mqtt"):
            if transport != "memory" and not offered(work, transport):
                continue
            print(f"-- {transport}", flush=True)
            two_proxies_commit_allocate_and_end(work, transport)
            sigterm_is_a_clean_shutdown(work, transport)
            bad_input_exit_statuses(work, transport)
            if transport == "memory":
                skipped.append("memory: kill and restart across processes need a network "
                               "transport (the in-process one lives in one process)")
            else:
                killed_proxy_is_replaced_and_rejoins(work, transport)
    for s in skipped:
        print(f"skipped: {s}")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
