#!/usr/bin/env python3
"""`rapteam proxy` run as a user runs it: child processes on loopback, every wait bounded.

Usage: proxy_processes_test.py RAPTEAM TRANSPORT [GROUP]
       (TRANSPORT: memory, tcp or mqtt; GROUP: basic, the default, final-state or malformed)

basic, for every transport, checks:
  - two proxies of one process commit to a plan, allocate its role and end it, exiting 0 with a
    final status line;
  - SIGTERM is a clean shutdown: roles handed back, a final status line, exit 0;
  - bad usage exits 2 (an unknown --proxy, an --epoch after the clock's now or more than 1e9 s
    ago, a fault probability outside [0, 1]) and a bad roster exits 1, located.
Across processes (tcp and mqtt):
  - two proxies in processes of their own commit to a plan, allocate its role and end it;
  - a proxy killed with SIGKILL is believed failed by its teammate, which takes over its role
    within the failure time (--failure-time), and restarted it rejoins and learns the plan;
  - tcp: a peer whose certificate is not from the team's CA is refused (logged), learns nothing
    and is believed failed; mqtt: a proxy with a wrong password is refused by the broker and
    exits 1 saying so;
  - mqtt: --until-idle waits while messages lost to a broker not reached yet await their retry.
final-state, for every transport (tcp and mqtt with each proxy in a process of its own, all given
one --epoch):
  - the plan test that `rapteam run --roster` runs on the simulated clock and the in-process
    transport (fire sensed, role taken, fire out) reaches the same final state on the real clock:
    every proxy knows the plan achieved, holds no role, believes nobody failed, and the role was
    held by the same RAP as there and by no other; and so again with --fault-drop 0.2
    --fault-duplicate 0.1 (faults injected under the reliable transport: counted, repaired);
  - --epoch: each process's times (its log's start, its status lines) count from the epoch.
malformed (tcp and mqtt): bytes that are no frame, sent to a proxy under its teammate's name,
  are logged and close only the connection they came on (tcp, over TLS with the teammate's
  certificate) or are dropped (mqtt, published by another client with the teammate's
  credentials); both proxies go on and the plan is established and allocated.
tcp makes the team's keys with `rapteam keys` in a temporary folder; mqtt runs a Mosquitto broker
with the configuration shipped in examples/deployment/mosquitto/ on a free loopback port (a fresh
one per case, so that no case sees another's persistent sessions), with a password file made by
mosquitto_passwd, and exits 77 (skipped) when mosquitto is not installed. Every child process is
stopped at the end, failed or not, and dies with this script if it is killed (PR_SET_PDEATHSIG).
"""
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

# The script's folder, also where PYTHONSAFEPATH leaves it off sys.path.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from child_processes import DEADLINE, SKIP, Broker, Child, die_with_parent, free_port  # noqa: E402

RAPTEAM = sys.argv[1]
TRANSPORT = sys.argv[2] if len(sys.argv) > 2 else "memory"
GROUP = sys.argv[3] if len(sys.argv) > 3 else "basic"  # basic, final-state or malformed
FAILURE_TIME = 2.0  # --failure-time of the kill and restart case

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
RAPS = ["brigade-1", "brigade-2"]
PLAN = "Fight Fire[location=b3]"
ROLE = "Fight Fire[location=b3]/Primary"
FIRE = "Fire:b3:location=b3,extinguished=false"
OUT = "Fire:b3:location=b3,extinguished=true"

failures = []
skipped = []
children = []  # every Child started (start_child), stopped at the end whatever happened


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {TRANSPORT}: {what}", flush=True)
    return condition


def start_child(argv, name):
    child = Child(argv, name)
    children.append(child)
    return child


def proxy_status(line, rap):
    return next(p for p in line["proxies"] if p["id"] == rap)


def plan_state(status, plan=PLAN):
    return next((p["state"] for p in status["plans"] if p["plan"] == plan), None)


def statuses(stdout):
    return [json.loads(line) for line in stdout.splitlines() if line.startswith("{")]


PASSWORDS = {"brigade-1": "b1-secret-pw", "brigade-2": "b2-secret-pw"}


class Team:
    """One case's files: plans, roster (fresh ports or a fresh broker), and for tcp the keys."""

    def __init__(self, base, name, keys=None, credentials=None, broker=None):
        self.dir = os.path.join(base, name)
        os.makedirs(self.dir)
        self.plans = os.path.join(self.dir, "fight_fire.xml")
        with open(self.plans, "w") as f:
            f.write(PLANS)
        self.keys = keys
        self.broker = broker
        self.own_broker = TRANSPORT == "mqtt" and broker is None
        if self.own_broker:
            self.broker = Broker(self.dir, PASSWORDS)
        credentials = credentials or PASSWORDS
        for rap in RAPS:
            path = os.path.join(self.dir, f"{rap}.mqtt")
            with open(path, "w") as f:
                f.write(f"{rap}\n{credentials[rap]}\n")
            os.chmod(path, 0o600)
        self.ports = {rap: free_port() for rap in RAPS}
        self.roster = os.path.join(self.dir, "team.xml")
        with open(self.roster, "w") as f:
            f.write(self.roster_text())

    def roster_text(self):
        def extra(rap):
            if TRANSPORT == "tcp":
                return f'<Endpoint Host="127.0.0.1" Port="{self.ports[rap]}"/>'
            if TRANSPORT == "mqtt":
                return f'<Credentials File="{rap}.mqtt"/>'
            return ""

        body = "\n".join(
            f'<Rap Id="{rap}" Kind="agent" Adapter="scripted" Capacity="1">'
            f'<Member Team="Response Team"/><Capability Name="FightFire" Value="{value}"/>'
            f"{extra(rap)}</Rap>"
            for rap, value in zip(RAPS, (0.9, 0.6)))
        broker = (f'<Broker Host="127.0.0.1" Port="{self.broker.port}" Prefix="rapteam"/>'
                  if self.broker else "")
        return f"""<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  {broker}
  {body}
</Roster>
"""

    def args(self, *raps, keys=None):
        out = ["--roster", self.roster, "--plans", self.plans, "--transport", TRANSPORT]
        for rap in raps:
            out += ["--proxy", rap]
        if TRANSPORT == "tcp":
            out += ["--keys", keys or self.keys]
        return out

    def run(self, args, timeout=DEADLINE + 10):
        return subprocess.run([RAPTEAM, "proxy"] + args, capture_output=True, text=True,
                              timeout=timeout, preexec_fn=die_with_parent)

    def start(self, rap, *extra, keys=None):
        return start_child([RAPTEAM, "proxy"] + self.args(rap, keys=keys) + ["--json", *extra], rap)

    def close(self):
        if self.own_broker:
            self.broker.stop()


def one_process_commits_allocates_and_ends(team):
    r = team.run(team.args(*RAPS) + ["--json", "--until-idle", "1", "--sense",
                                     f"0.2:brigade-1:{FIRE}", "--sense", f"1.5:brigade-1:{OUT}"])
    if not check(r.returncode == 0, f"two proxies exit 0 (got {r.returncode}: "
                                    f"{r.stderr[-800:]})"):
        return
    lines = statuses(r.stdout)
    if not check(lines and lines[-1].get("final"), "a final status line"):
        return
    final = lines[-1]
    for rap in RAPS:
        check(plan_state(proxy_status(final, rap)) == "achieved",
              f"{rap} knows the plan ended achieved")
    # The proxy that sensed the fire offers the role to its own RAP first (Algorithm 3, lines
    # 5-7); the other proxy learns who holds it.
    check(any(ROLE in proxy_status(l, "brigade-1")["roles_held"] for l in lines[:-1]),
          "brigade-1 held the role")
    check(not any(proxy_status(l, "brigade-2")["roles_held"] for l in lines),
          "brigade-2 never held it as well")
    for rap in RAPS:
        check(proxy_status(final, rap)["messages_sent"] > 0, f"{rap} sent messages")
        check(proxy_status(final, rap)["messages_received"] > 0, f"{rap} received messages")
        check(proxy_status(final, rap)["peers_failed"] == [], f"{rap} believes nobody failed")
    check(final.get("transport", {}).get("kind") == TRANSPORT, "the status names the transport")
    if TRANSPORT != "memory":
        check(final["transport"].get("data_frames", 0) > 0, "the status counts data frames")
    if TRANSPORT == "tcp":
        check(final["transport"].get("accepts_failed") == 0,
              "the status counts failed accepts (none here)")
    for line in r.stderr.splitlines():
        json.loads(line)  # every log line is a JSON object


def sigterm_is_a_clean_shutdown(team):
    p = start_child([RAPTEAM, "proxy"] + team.args(*RAPS) + ["--json", "--sense",
                                                        f"0.1:brigade-1:{FIRE}"], "both")
    held = p.wait_for(lambda s: proxy_status(s, "brigade-1")["roles_held"])
    check(held, "brigade-1 took the role before the signal")
    p.signal(signal.SIGTERM)
    status = p.wait()
    if not check(status is not None, "SIGTERM ends the process"):
        p.stop()
        return
    check(status == 0, f"SIGTERM exits 0 (got {status})")
    final = p.wait_for(lambda s: s.get("final"), timeout=2)
    if check(final, "a final status line after SIGTERM"):
        for rap in RAPS:
            check(not proxy_status(final, rap)["roles_held"], f"{rap} handed its roles back")
    check(any("SIGTERM" in l.get("message", "") for l in p.log_lines()),
          "the shutdown is logged")


def bad_input_exit_statuses(team):
    r = team.run(team.args("brigade-l"))
    check(r.returncode == 2 and "did you mean 'brigade-1'" in r.stderr,
          f"an unknown --proxy is bad usage, with a did-you-mean ({r.stderr})")
    args = team.args("brigade-1")
    args[args.index("--roster") + 1] += ".missing"
    r = team.run(args)
    check(r.returncode == 2, "a missing roster file is bad usage")
    bad = os.path.join(team.dir, "bad.xml")
    with open(bad, "w") as f:
        f.write(team.roster_text().replace("<Member", "<Membr", 1))
    args = team.args("brigade-1")
    args[args.index("--roster") + 1] = bad
    r = team.run(args)
    check(r.returncode == 1 and "bad.xml:" in r.stderr,
          f"a roster with a mistake exits 1, located ({r.stderr})")
    r = team.run(team.args("brigade-1") + ["--epoch", f"{time.time() + 3600:.0f}"])
    check(r.returncode == 2 and "--epoch" in r.stderr and "later than" in r.stderr,
          f"an --epoch after the system clock's now is bad usage ({r.stderr})")
    r = team.run(team.args("brigade-1") + ["--epoch", "1000"])
    check(r.returncode == 2 and "--epoch" in r.stderr,
          f"an --epoch more than 1e9 s ago is bad usage ({r.stderr})")
    r = team.run(team.args("brigade-1") + ["--fault-drop", "1.5"])
    check(r.returncode == 2 and "--fault-drop" in r.stderr,
          f"a --fault-drop outside [0, 1] is bad usage ({r.stderr})")
    if TRANSPORT == "tcp":
        args = team.args("brigade-1")
        del args[args.index("--keys"):args.index("--keys") + 2]
        r = team.run(args)
        check(r.returncode == 2 and "--keys" in r.stderr,
              f"tcp without --keys is bad usage, naming --keys ({r.stderr})")
        r = team.run(team.args("brigade-1") + ["--plain-tcp-for-loopback-benchmarks"])
        check(r.returncode == 2 and "choose one" in r.stderr,
              f"--keys with --plain-tcp-for-loopback-benchmarks is bad usage ({r.stderr})")
    if TRANSPORT == "mqtt":
        nobroker = os.path.join(team.dir, "nobroker.xml")
        with open(nobroker, "w") as f:
            f.write("\n".join(l for l in team.roster_text().splitlines() if "<Broker" not in l))
        args = team.args("brigade-1")
        args[args.index("--roster") + 1] = nobroker
        r = team.run(args)
        check(r.returncode == 1 and "nobroker.xml" in r.stderr and "<Broker" in r.stderr,
              f"mqtt with a roster without <Broker> exits 1, located ({r.stderr})")


def until_idle_waits_for_a_broker_not_reached_yet(team):
    """mqtt: the broker is down when the proxies sense and send; --until-idle must not stop the
    run while those messages await their acknowledgement: still running at 3 s (the senses at
    0.2 and 1.5 s, idle 1 s, would have ended it at 2.5 s), the broker then started, the messages
    go on their retry and the run ends with both proxies knowing the plan achieved."""
    port = team.broker.port
    team.broker.stop()
    p = start_child([RAPTEAM, "proxy"] + team.args(*RAPS) + [
        "--json", "--until-idle", "1", "--sense", f"0.2:brigade-1:{FIRE}",
        "--sense", f"1.5:brigade-1:{OUT}"], "both")
    try:
        waiting = p.wait_for(lambda s: s["time"] >= 3.0 and not s.get("final"))
        if not check(waiting, "--until-idle does not stop while messages await acknowledgement"):
            return
        team.broker = Broker(team.dir, PASSWORDS, port=port)
        final = p.wait_for(lambda s: s.get("final"), timeout=DEADLINE + 10)
        if check(final, "the run ends once the messages got through"):
            for rap in RAPS:
                check(plan_state(proxy_status(final, rap)) == "achieved",
                      f"after the broker came up {rap} knows the plan ended achieved")
        check(p.wait() == 0, "and exits 0")
    finally:
        p.stop()


def two_processes_commit_allocate_and_end(team):
    b2 = team.start("brigade-2")
    b1 = team.start("brigade-1", "--sense", f"0.5:brigade-1:{FIRE}")
    try:
        check(b1.wait_for(lambda s: ROLE in proxy_status(s, "brigade-1")["roles_held"]),
              "across processes: brigade-1 takes the role")
        check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "active"),
              "across processes: brigade-2 learns the plan")
        b1.stop()
        b2.stop()
        check(b1.p.returncode == 0 and b2.p.returncode == 0,
              f"across processes: both exit 0 on SIGTERM ({b1.p.returncode}, {b2.p.returncode})")
        check(not any(proxy_status(l, "brigade-2")["roles_held"] for l in b2.seen),
              "across processes: brigade-2 never held the role as well")
    finally:
        b1.stop()
        b2.stop()
    # The end of the plan, across processes.
    b2 = team.start("brigade-2")
    b1 = team.start("brigade-1", "--sense", f"0.5:brigade-1:{FIRE}",
                    "--sense", f"2.5:brigade-1:{OUT}")
    try:
        check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "achieved"),
              "across processes: brigade-2 learns that the plan ended achieved")
        check(b1.wait_for(lambda s: plan_state(proxy_status(s, "brigade-1")) == "achieved"),
              "across processes: brigade-1 ends the plan achieved")
    finally:
        b1.stop()
        b2.stop()


def killed_proxy_is_replaced_and_rejoins(team):
    """brigade-1 senses the fire and takes the role; killed (SIGKILL), brigade-2 believes it failed
    and takes the role over within the failure time; brigade-1 restarted learns the plan and that
    brigade-2 holds the role, which it does not take back."""
    ft = ["--failure-time", str(FAILURE_TIME)]
    b2 = team.start("brigade-2", *ft)
    b1 = team.start("brigade-1", *ft, "--sense", f"0.5:brigade-1:{FIRE}")
    try:
        if not check(b1.wait_for(lambda s: ROLE in proxy_status(s, "brigade-1")["roles_held"]),
                     "brigade-1 takes the role"):
            return
        if not check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "active"),
                     "brigade-2 learns the plan"):
            return
        killed = time.monotonic()
        b1.signal(signal.SIGKILL)
        b1.wait()
        # Failure detection takes the failure time at most (MQTT: the will goes at once); a status
        # line comes once a second, and the allocation after it takes a moment more.
        failed = b2.wait_for(lambda s: "brigade-1" in proxy_status(s, "brigade-2")["peers_failed"])
        if check(failed, "brigade-2 believes the killed brigade-1 failed"):
            elapsed = time.monotonic() - killed
            print(f"{TRANSPORT}: brigade-1 believed failed {elapsed:.1f} s after SIGKILL "
                  f"(failure time {FAILURE_TIME} s)", flush=True)
            check(elapsed < FAILURE_TIME + 1.5,
                  f"believed failed within the failure time (+ 1.5 s for the status line): "
                  f"{elapsed:.1f} s")
        took = b2.wait_for(lambda s: ROLE in proxy_status(s, "brigade-2")["roles_held"])
        if check(took, "brigade-2 takes the killed proxy's role"):
            elapsed = time.monotonic() - killed
            print(f"{TRANSPORT}: role reallocated {elapsed:.1f} s after SIGKILL", flush=True)
            check(elapsed < FAILURE_TIME + 3.0,
                  f"reallocated within the failure time (+ 3 s for the status line and the "
                  f"allocation): {elapsed:.1f} s")
        b1 = team.start("brigade-1", *ft)
        rejoined = time.monotonic()
        check(b1.wait_for(lambda s: plan_state(proxy_status(s, "brigade-1")) == "active"),
              "the restarted brigade-1 learns the plan")
        check(b2.wait_for(lambda s: "brigade-1" not in proxy_status(s, "brigade-2")["peers_failed"]),
              "brigade-2 believes brigade-1 back")
        print(f"{TRANSPORT}: restarted brigade-1 rejoined in {time.monotonic() - rejoined:.1f} s",
              flush=True)
        # Two more status lines of each: the role stays with brigade-2, and only there.
        for _ in range(2):
            l1 = b1.wait_for(lambda s: True, timeout=3)
            l2 = b2.wait_for(lambda s: True, timeout=3)
            check(l1 and not proxy_status(l1, "brigade-1")["roles_held"],
                  "the restarted brigade-1 does not take the role back")
            check(l2 and ROLE in proxy_status(l2, "brigade-2")["roles_held"],
                  "brigade-2 keeps the role")
    finally:
        b1.stop()
        b2.stop()


SCRIPT = """<TeamScript>
  <Sense Rap="brigade-1" Class="Fire" Id="b3">
    <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
  </Sense>
  <Advance Seconds="2"/>
  <Sense Rap="brigade-1" Class="Fire" Id="b3">
    <Field Name="location" Value="b3"/><Field Name="extinguished" Value="true"/>
  </Sense>
  <Advance Seconds="2"/>
</TeamScript>
"""


def simulated_run(team):
    """The same plan test on the simulated clock and the in-process transport (`rapteam run
    --roster`): the state each plan ended in, and who held each role on the way."""
    script = os.path.join(team.dir, "events.xml")
    with open(script, "w") as f:
        f.write(SCRIPT)
    r = subprocess.run([RAPTEAM, "run", "--roster", team.roster, "--plans", team.plans,
                        "--script", script, "--json"], capture_output=True, text=True,
                       timeout=DEADLINE, preexec_fn=die_with_parent)
    if not check(r.returncode == 0, f"the simulated run exits 0 ({r.stderr[-800:]})"):
        return None
    summary = json.loads(r.stdout)
    holders = {}
    for line in r.stderr.splitlines():  # "  0.000s  role R held by RAP"
        if " role " in line and " held by " in line:
            role, rap = line.split(" role ", 1)[1].split(" held by ")
            holders.setdefault(role.strip(), set()).add(rap.strip())
    return {"plans": {p["plan"]: p["state"] for p in summary["plans_known"]},
            "roles": summary["roles"], "holders": holders}


def reached(line, rap, expected):
    """The status of `rap` in `line` is the simulated run's final state: every plan known, in the
    state it ended in there, and no role held."""
    status = proxy_status(line, rap)
    return ({p["plan"]: p["state"] for p in status["plans"]} == expected["plans"]
            and not status["roles_held"])


def same_final_state_as_the_simulated_run(team, faults=False):
    """The plan test of simulated_run on the real clock over this transport (for tcp and mqtt
    each proxy in a process of its own, with one --epoch), with --fault-drop 0.2
    --fault-duplicate 0.1 when `faults`: every proxy reaches the simulated run's final state, the
    role is held by the RAP that held it there and by no other, and nobody is believed failed."""
    what = "with 20 % dropped and 10 % duplicated" if faults else "without faults"
    expected = simulated_run(team)
    if not expected:
        return
    check(expected["plans"] == {PLAN: "achieved"} and expected["roles"] == []
          and expected["holders"] == {ROLE: {"brigade-1"}},
          f"the simulated run achieves the plan, brigade-1 holding the role ({expected})")
    epoch = time.time() - 1.0
    extra = ["--epoch", f"{epoch:.6f}"]
    senses = ["--sense", f"0.5:brigade-1:{FIRE}", "--sense", f"2.5:brigade-1:{OUT}"]

    def fault_args(seed):
        return ["--fault-drop", "0.2", "--fault-duplicate", "0.1",
                "--fault-seed", str(seed)] if faults else []

    spawned = time.time()
    if TRANSPORT == "memory":
        # Seed 5: the two proxies of one process exchange few frames (no heartbeats where other
        # frames flow), and seed 7's draws duplicated none of them.
        children_here = {"both": start_child([RAPTEAM, "proxy"] + team.args(*RAPS) + [
            "--json", *extra, *fault_args(5), *senses], "both")}
        watch = {"brigade-1": "both", "brigade-2": "both"}
    else:
        children_here = {"brigade-2": team.start("brigade-2", *extra, *fault_args(11)),
                         "brigade-1": team.start("brigade-1", *extra, *fault_args(7), *senses)}
        watch = {rap: rap for rap in RAPS}
    try:
        for rap, name in watch.items():
            line = children_here[name].wait_for(lambda s: reached(s, rap, expected))
            if not check(line, f"{what}: {rap} reaches the simulated run's final state "
                               f"{expected['plans']} (last seen: "
                               f"{children_here[name].seen[-1:] if children_here[name].seen else None})"):
                return
            check(proxy_status(line, rap)["peers_failed"] == [],
                  f"{what}: {rap} believes nobody failed")
        first_line = min((c.seen[0] for c in children_here.values() if c.seen),
                         key=lambda s: s["time"], default=None)
        read = time.time()
        held = {}
        for c in children_here.values():
            for line in c.seen:
                for status in line["proxies"]:
                    for role in status["roles_held"]:
                        held.setdefault(role, set()).add(status["id"])
        check(held == expected["holders"],
              f"{what}: the role is held as in the simulated run ({held} vs "
              f"{expected['holders']})")
        if faults:
            dropped = sum(c.seen[-1]["transport"].get("faults_dropped", 0)
                          for c in children_here.values())
            duplicated = sum(c.seen[-1]["transport"].get("faults_duplicated", 0)
                             for c in children_here.values())
            check(dropped > 0 and duplicated > 0,
                  f"{what}: frames were dropped ({dropped}) and duplicated ({duplicated})")
            if TRANSPORT != "memory":
                check(sum(c.seen[-1]["transport"].get("retransmissions", 0)
                          for c in children_here.values()) > 0,
                      f"{what}: the reliable transport sent the lost frames again")
        # --epoch: every process tells time since the one epoch, so its times lie between the
        # moment this script spawned it and the moment it read its output, on the epoch's clock.
        for name, c in children_here.items():
            started = [e for e in c.log_lines() if e.get("message", "").startswith("started")]
            if check(started, f"{name} logs its start"):
                t = started[0]["time"]
                check(spawned - epoch - 0.01 <= t <= read - epoch + 0.01,
                      f"--epoch: {name}'s start is logged at {t:.3f} s since the epoch, between "
                      f"{spawned - epoch:.3f} and {read - epoch:.3f}")
        if first_line:
            check(first_line["time"] <= read - epoch + 0.01,
                  "--epoch: status lines tell time since the epoch")
    finally:
        for c in children_here.values():
            c.stop()


def same_final_state_with_faults(team):
    same_final_state_as_the_simulated_run(team, faults=True)


def malformed_frame_disconnects_only_its_sender(team):
    """brigade-1 runs with brigade-2 in processes of their own; something sends brigade-1 bytes
    that are no frame, under brigade-2's name. tcp: over TLS with brigade-2's team certificate,
    as the first frame of a connection: brigade-1 closes that connection (logged: malformed
    frame) and only it. mqtt: published into brigade-1's inbox with brigade-2's credentials by
    another client: brigade-1 drops it (logged), and neither proxy's broker connection is touched
    (over MQTT the only connection a frame arrives on is the receiver's own, to the broker). Both
    then go on: the plan is established, its role allocated and brigade-2 learns it."""
    b2 = team.start("brigade-2")
    b1 = team.start("brigade-1", "--sense", f"2:brigade-1:{FIRE}")
    try:
        if not check(b1.wait_for(lambda s: True), "brigade-1 is up"):
            return
        junk = b"\0\0\0\x09not-a-frm"
        if TRANSPORT == "tcp":
            import ssl
            context = ssl.SSLContext(ssl.PROTOCOL_TLS_CLIENT)
            context.check_hostname = False
            context.load_verify_locations(os.path.join(team.keys, "ca.crt"))
            context.load_cert_chain(os.path.join(team.keys, "proxies", "brigade-2.crt"),
                                    os.path.join(team.keys, "proxies", "brigade-2.key"))
            with socket.create_connection(("127.0.0.1", team.ports["brigade-1"]),
                                          timeout=DEADLINE) as raw:
                with context.wrap_socket(raw) as tls:
                    tls.sendall(junk)
                    try:
                        closed = tls.recv(1) == b""
                    except TimeoutError:  # nothing within DEADLINE: still open
                        closed = False
                    except (ssl.SSLError, OSError):  # reset, or TLS torn down: closed
                        closed = True
                    check(closed, "brigade-1 closes the connection that sent a malformed frame")
        else:
            r = subprocess.run(["mosquitto_pub", "-h", "127.0.0.1", "-p", str(team.broker.port),
                                "-u", "brigade-2", "-P", PASSWORDS["brigade-2"], "-q", "1",
                                "-t", "rapteam/brigade-1/inbox/brigade-2", "-s"],
                               input=junk, capture_output=True, timeout=DEADLINE)
            check(r.returncode == 0, f"mosquitto_pub publishes the malformed frame ({r.stderr})")
        end = time.monotonic() + DEADLINE
        while time.monotonic() < end and not any(
                "malformed frame" in e.get("message", "") for e in b1.log_lines()):
            b1.wait_for(lambda s: True, timeout=0.5)
        check(any(e.get("level") == "warning" and "malformed frame" in e.get("message", "")
                  for e in b1.log_lines()),
              "brigade-1 logs the malformed frame as a warning")
        check(b1.p.poll() is None and b2.p.poll() is None, "both proxies go on running")
        check(b1.wait_for(lambda s: ROLE in proxy_status(s, "brigade-1")["roles_held"]),
              "after the malformed frame brigade-1 still takes the role")
        check(b2.wait_for(lambda s: plan_state(proxy_status(s, "brigade-2")) == "active"),
              "after the malformed frame brigade-2 (its real sender) still learns the plan")
        line = b1.wait_for(lambda s: True)
        if TRANSPORT == "tcp":
            check(line and line["transport"].get("connections_refused", 0) == 1,
                  "only the connection that sent the malformed frame was closed")
        else:
            check(line and line["transport"]["broker"].get("brigade-1") == "connected",
                  "brigade-1 stays connected to the broker")
            l2 = b2.wait_for(lambda s: True)
            check(l2 and l2["transport"]["broker"].get("brigade-2") == "connected",
                  "brigade-2 stays connected to the broker")
        check(not proxy_status(line, "brigade-1")["peers_failed"] if line else False,
              "brigade-1 believes brigade-2 alive")
    finally:
        b1.stop()
        b2.stop()


def outsider_is_refused(team, base):
    if TRANSPORT == "tcp":
        # Keys of another team: a CA of its own, certificates for the same names.
        other = os.path.join(base, "other-keys")
        r = subprocess.run([RAPTEAM, "keys", "--out", other, "--roster", team.roster, "--team",
                            "Intruders"], capture_output=True, text=True, timeout=DEADLINE)
        if not check(r.returncode == 0, f"rapteam keys for another team ({r.stderr})"):
            return
        ft = ["--failure-time", str(FAILURE_TIME)]
        b1 = team.start("brigade-1", *ft, "--sense", f"0.5:brigade-1:{FIRE}")
        intruder = team.start("brigade-2", *ft, keys=other)
        try:
            check(b1.wait_for(lambda s: "brigade-2" in proxy_status(s, "brigade-1")["peers_failed"]),
                  "a peer with another CA's certificate is never heard, and believed failed")
            l = intruder.wait_for(lambda s: True)
            check(l and plan_state(proxy_status(l, "brigade-2")) is None,
                  "the peer with another CA's certificate learns nothing of the plan")
            l = b1.wait_for(lambda s: True)
            check(l and l["transport"].get("connections_refused", 0) > 0,
                  "the refused connection is counted")
            check(any(e.get("level") == "warning" and "refused" in e.get("message", "")
                      and "TLS handshake failed" in e.get("message", "")
                      for e in b1.log_lines()),
                  "the refusal is logged with its reason")
        finally:
            b1.stop()
            intruder.stop()
    elif TRANSPORT == "mqtt":
        # The team's broker; brigade-2's credentials file has another password.
        wrong = Team(base, "wrong-password", broker=team.broker,
                     credentials={"brigade-1": PASSWORDS["brigade-1"], "brigade-2": "not-it"})
        try:
            b1 = team.start("brigade-1")
            start = time.monotonic()
            r = wrong.run(wrong.args("brigade-2") + ["--json"])
            check(r.returncode == 1, f"a proxy with a wrong password exits 1 (got {r.returncode})")
            check(time.monotonic() - start < DEADLINE, "and soon")
            check("refused" in r.stderr, f"it says the broker refused it ({r.stderr[-500:]})")
            l = b1.wait_for(lambda s: True)
            check(l and l["transport"]["broker"].get("brigade-1") == "connected",
                  "the team's proxy stays connected")
            b1.stop()
        finally:
            wrong.close()


def main():
    if TRANSPORT == "mqtt" and Broker.missing():
        print(f"skipped: mqtt: {Broker.missing()} (scripts/install-deps.sh)")
        return SKIP
    started = time.monotonic()
    with tempfile.TemporaryDirectory() as base:
        keys = None
        teams = []
        try:
            if TRANSPORT == "tcp":
                keys = os.path.join(base, "keys")
                probe = Team(base, "keys-roster")
                r = subprocess.run([RAPTEAM, "keys", "--out", keys, "--roster", probe.roster],
                                   capture_output=True, text=True, timeout=DEADLINE)
                if not check(r.returncode == 0, f"rapteam keys makes the team's keys ({r.stderr})"):
                    return 1
            if GROUP == "final-state":
                cases = [same_final_state_as_the_simulated_run, same_final_state_with_faults]
            elif GROUP == "malformed":
                cases = [malformed_frame_disconnects_only_its_sender]
            else:
                cases = [one_process_commits_allocates_and_ends, sigterm_is_a_clean_shutdown,
                         bad_input_exit_statuses]
                if TRANSPORT == "mqtt":
                    cases += [until_idle_waits_for_a_broker_not_reached_yet]
                if TRANSPORT != "memory":
                    cases += [two_processes_commit_allocate_and_end,
                              killed_proxy_is_replaced_and_rejoins]
            for case in cases:
                t = time.monotonic()
                team = Team(base, case.__name__, keys=keys)
                teams.append(team)
                case(team)
                team.close()
                print(f"{TRANSPORT}: {case.__name__}: {time.monotonic() - t:.1f} s", flush=True)
            if TRANSPORT != "memory" and GROUP == "basic":
                t = time.monotonic()
                team = Team(base, "outsider", keys=keys)
                teams.append(team)
                outsider_is_refused(team, base)
                team.close()
                print(f"{TRANSPORT}: outsider_is_refused: {time.monotonic() - t:.1f} s",
                      flush=True)
            elif TRANSPORT == "memory" and GROUP == "basic":
                skipped.append("memory: kill, restart and refusal across processes need a network "
                               "transport (the in-process one lives in one process)")
        finally:
            for c in children:
                c.stop()
            for team in teams:
                team.close()
    for s in skipped:
        print(f"skipped: {s}")
    print(f"{TRANSPORT}: {time.monotonic() - started:.1f} s in all")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
