#!/usr/bin/env python3
"""Crash-safe proxies across processes (issue 14, docs/journal.md): a team of 20 `rapteam proxy`
processes on loopback, each on its own journal (--journal), allocates 20 roles while a proxy is
killed with SIGKILL 10 times at random moments and started again on its journal each time.

Usage: proxy_kill_test.py RAPTEAM TRANSPORT [SEED]   (TRANSPORT: tcp or mqtt)

The workload: one plan template (a fire to fight, one role), 20 brigades of capacity 1; the 20
fires are sensed by brigades 0-4 (4 each, one every 0.3 s), so that most roles travel to another
process. The kills: 10 moments drawn from random.Random(SEED) (default 14) while the fires are
sensed and allocated, each killing a brigade drawn from the same generator; the killed process is
started again at once with the same arguments on its journal (a sense whose moment passed is given
again at once: its RAP, a sensor, was not acknowledged either). Checked:
  - at the end every role is held by exactly one brigade (none lost, none doubled), for two
    status lines in a row of every process;
  - (over tcp a restart is quicker than the failure time, so nobody is believed failed; over mqtt
    the broker's last will tells the team at once that the killed proxy failed, so its roles may
    be reallocated meanwhile, and the conflict rule leaves one holder when it is back);
  - no teammate's transport took a restarted proxy for one that lost its state (it runs as the
    incarnation in its journal, and its numbering goes on);
  - every journal passes `PRAGMA integrity_check` and `rapteam journal check`.
Every wait is bounded; every process this script started is stopped at the end (by its PID) and
dies with this script (PR_SET_PDEATHSIG). mqtt runs its own Mosquitto on a free loopback port
(child_processes.Broker) and exits 77 (skipped) where it is not installed.
"""
import json
import os
import random
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time

# The script's folder, also where PYTHONSAFEPATH leaves it off sys.path.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from child_processes import SKIP, Broker, Child  # noqa: E402

RAPTEAM = sys.argv[1]
TRANSPORT = sys.argv[2]
SEED = int(sys.argv[3]) if len(sys.argv) > 3 else 14

BRIGADES = [f"brigade-{i:02d}" for i in range(20)]
FIRES = [f"f{k:02d}" for k in range(20)]
SENSORS = BRIGADES[:5]
FIRST_SENSE, SENSE_STEP = 1.0, 0.3  # fire k at 1.0 + 0.3 k s of its sensor's run
KILLS = int(os.environ.get("RAPTEAM_KILLS", "10"))  # (fewer only to investigate)
DEADLINE = 40.0  # the whole run after the team started, kills and settling included
FAILURE_TIME = "8"  # tcp: longer than a restart under load, so that nobody is believed failed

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

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {TRANSPORT}: {what}", flush=True)
    return condition


def role(fire):
    return f"Fight Fire[location={fire}]/Primary"


def sense_at(k):
    return FIRST_SENSE + SENSE_STEP * (k // len(SENSORS))


class Proxy:
    """One brigade's process (a Child), started again on the same journal after each kill; its
    reader thread keeps the latest status line and every role it was ever seen holding."""

    def __init__(self, team, rap):
        self.team, self.rap = team, rap
        self.journal = os.path.join(team.dir, f"{rap}.journal")
        self.child = None
        self.runs = []  # every Child started, the current one last
        self.started_at = 0.0
        self.lock = threading.Lock()
        self.latest = None
        self.lines = 0
        self.held_ever = set()

    def senses(self, elapsed):
        out = []
        for k, fire in enumerate(FIRES):
            if SENSORS[k % len(SENSORS)] == self.rap:
                at = max(0.1, sense_at(k) - elapsed)
                out += ["--sense", f"{at:.2f}:{self.rap}:Fire:{fire}:location={fire},"
                                   f"extinguished=false"]
        return out

    def start(self, elapsed):
        argv = [RAPTEAM, "proxy"] + self.team.args(self.rap) + [
            "--json", "--journal", self.journal] + self.senses(elapsed)
        with self.lock:
            self.latest = None
            # Under the lock, so that the new run's first status line finds itself current.
            self.child = Child(argv, self.rap, on_status=self._status)
            self.runs.append(self.child)
        self.started_at = time.monotonic()

    def _status(self, child, status):
        mine = next(s for s in status["proxies"] if s["id"] == self.rap)
        with self.lock:
            if child is self.child:  # not a line a killed run printed before it died
                self.latest = mine
                self.lines += 1
                self.held_ever.update(mine["roles_held"])

    @property
    def log(self):
        """The log lines of every run, in order."""
        return [line for child in self.runs for line in child.log]

    def status(self):
        with self.lock:
            return self.latest, self.lines

    def kill(self):
        """SIGKILL to the PID this script started, and its end waited for."""
        if self.child and self.child.kill(timeout=10) is None:
            raise RuntimeError(f"{self.rap} (PID {self.child.p.pid}) outlived SIGKILL by 10 s")

    def signal_kill(self):
        if self.child:
            self.child.signal(signal.SIGKILL)

    def stop(self):
        if self.child:
            self.child.kill(timeout=10)


def free_ports(n):
    """n different free loopback ports below the ephemeral range (ip_local_port_range): a killed
    proxy's port must still be free when it starts again, and the kernel hands ephemeral ports to
    every connection a restarted teammate opens meanwhile. Each is bound once to see that it is
    free; which ones is not part of the test's outcome (SystemRandom, not the seed)."""
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
            low = int(f.read().split()[0])
    except (OSError, ValueError, IndexError):
        low = 32768
    pick = random.SystemRandom()
    ports = []
    while len(ports) < n:
        port = pick.randrange(10000, max(10001, low))
        if port in ports:
            continue
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
        ports.append(port)
    return ports


class Team:
    def __init__(self, base):
        self.dir = os.path.join(base, "team")
        os.makedirs(self.dir)
        self.plans = os.path.join(self.dir, "fight_fire.xml")
        with open(self.plans, "w") as f:
            f.write(PLANS)
        self.passwords = {rap: f"{rap}-pw-{SEED}" for rap in BRIGADES}
        self.broker = Broker(self.dir, self.passwords) if TRANSPORT == "mqtt" else None
        self.ports = dict(zip(BRIGADES, free_ports(len(BRIGADES))))
        for rap in BRIGADES:
            path = os.path.join(self.dir, f"{rap}.mqtt")
            with open(path, "w") as f:
                f.write(f"{rap}\n{self.passwords[rap]}\n")
            os.chmod(path, 0o600)
        self.roster = os.path.join(self.dir, "team.xml")
        with open(self.roster, "w") as f:
            f.write(self.roster_text())
        self.keys = None
        if TRANSPORT == "tcp":
            self.keys = os.path.join(self.dir, "keys")
            r = subprocess.run([RAPTEAM, "keys", "--out", self.keys, "--roster", self.roster],
                               capture_output=True, text=True, timeout=60)
            if r.returncode != 0:
                raise RuntimeError(f"rapteam keys: {r.stderr}")

    def roster_text(self):
        def extra(rap):
            if TRANSPORT == "tcp":
                return f'<Endpoint Host="127.0.0.1" Port="{self.ports[rap]}"/>'
            return f'<Credentials File="{rap}.mqtt"/>'

        body = "\n".join(
            f'<Rap Id="{rap}" Kind="agent" Adapter="scripted" Capacity="1">'
            f'<Member Team="Response Team"/>'
            f'<Capability Name="FightFire" Value="{0.5 + 0.02 * i:.2f}"/>{extra(rap)}</Rap>'
            for i, rap in enumerate(BRIGADES))
        broker = (f'<Broker Host="127.0.0.1" Port="{self.broker.port}" Prefix="rapteam"/>'
                  if self.broker else "")
        return f"""<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  {broker}
  {body}
</Roster>
"""

    def args(self, rap):
        out = ["--roster", self.roster, "--plans", self.plans, "--transport", TRANSPORT,
               "--proxy", rap]
        if TRANSPORT == "tcp":
            out += ["--keys", self.keys, "--failure-time", FAILURE_TIME]
        return out

    def close(self):
        if self.broker:
            self.broker.stop()


def holders(proxies):
    """role -> the brigades whose latest status line holds it, and whether every process has
    printed a status line since it was (last) started."""
    out = {role(f): [] for f in FIRES}
    complete = True
    for p in proxies.values():
        latest, _ = p.status()
        if latest is None:
            complete = False
            continue
        for r in latest["roles_held"]:
            out.setdefault(r, []).append(p.rap)
    return out, complete


def settled(proxies):
    by_role, complete = holders(proxies)
    return complete and all(len(h) == 1 for h in by_role.values())


def wait_settled(proxies, until):
    """Settled in two status lines in a row of every process, or False at `until`."""
    while time.monotonic() < until:
        if settled(proxies):
            marks = {rap: p.status()[1] for rap, p in proxies.items()}
            while time.monotonic() < until and any(
                    p.status()[1] < marks[rap] + 1 for rap, p in proxies.items()):
                time.sleep(0.05)
            if settled(proxies):
                return True
        time.sleep(0.1)
    return False


def main():
    if TRANSPORT == "mqtt" and Broker.missing():
        print(f"skipped: mqtt: {Broker.missing()}")
        return SKIP
    rng = random.Random(SEED)
    last_sense = sense_at(len(FIRES) - 1)
    # The kills while the roles are sensed and allocated, at least 0.3 s apart.
    moments = sorted(rng.uniform(0.8, last_sense + 2.0) for _ in range(KILLS))
    for i in range(1, KILLS):
        moments[i] = max(moments[i], moments[i - 1] + 0.3)
    victims = [rng.choice(BRIGADES) for _ in range(KILLS)]
    print(f"{TRANSPORT}: seed {SEED}: kills at "
          + ", ".join(f"{m:.2f} s {v}" for m, v in zip(moments, victims)), flush=True)
    started = time.monotonic()
    proxies = {}
    with tempfile.TemporaryDirectory() as base:
        team = Team(base)
        print(f"{TRANSPORT}: the team's files made in {time.monotonic() - started:.1f} s",
              flush=True)
        try:
            for rap in BRIGADES:
                proxies[rap] = Proxy(team, rap)
            # The sensors last, so that their senses (counted from their own start) come once
            # the whole team runs.
            for rap in sorted(BRIGADES, key=lambda r: r in SENSORS):
                proxies[rap].start(0.0)
            t0 = time.monotonic()  # the senses count from about here
            until = t0 + DEADLINE
            for moment, victim in zip(moments, victims):
                while time.monotonic() < t0 + moment:
                    time.sleep(0.01)
                p = proxies[victim]
                p.kill()
                p.start(time.monotonic() - t0)
            print(f"{TRANSPORT}: {KILLS} kills done {time.monotonic() - t0:.1f} s after the "
                  f"start", flush=True)
            ok = wait_settled(proxies, until)
            for rap, p in proxies.items():
                check(p.child.running(), f"{rap} still runs (exit {p.child.p.poll()}): "
                                          f"{''.join(p.log[-5:])}")
            by_role, _ = holders(proxies)
            check(ok, f"every role is held by exactly one brigade within {DEADLINE:.0f} s "
                      f"(holders: {by_role})")
            lost = [r for r, h in by_role.items() if not h]
            doubled = [r for r, h in by_role.items() if len(h) > 1]
            check(not lost, f"0 lost (lost: {lost})")
            check(not doubled, f"0 doubled (doubled: {doubled})")
            # Each restart ran as the incarnation in its journal: no teammate took it for a
            # proxy that lost its state (the transport logs "X restarted (run A after B)").
            restarts = [l for p in proxies.values() for l in p.log if " restarted (run " in l]
            check(not restarts, f"no teammate saw a restart that lost its state: "
                                f"{restarts[:3]}")
            # For the record: how long each process took from its clock's start to its proxy
            # started (the journal opened and replayed, the network up), first runs and restarts.
            starts = []
            for p in proxies.values():
                for l in p.log:
                    if '"started (transport' in l:
                        starts.append(json.loads(l)["time"])
            if starts:
                starts.sort()
                print(f"{TRANSPORT}: {len(starts)} starts, to 'started' in "
                      f"{starts[len(starts) // 2] * 1000:.0f} ms (median), "
                      f"{starts[-1] * 1000:.0f} ms (most)", flush=True)
            # For the record, not checked: a role may move between brigades on the way even
            # without a kill (two offers accepted at once across processes, settled by the
            # conflict rule); what matters is the end.
            ever = {}
            for p in proxies.values():
                for r in p.held_ever:
                    ever.setdefault(r, set()).add(p.rap)
            print(f"{TRANSPORT}: {sum(len(h) > 1 for h in ever.values())} role(s) moved on the "
                  f"way", flush=True)
            print(f"{TRANSPORT}: settled {time.monotonic() - t0:.1f} s after the start",
                  flush=True)
        finally:
            t = time.monotonic()
            for p in proxies.values():
                p.signal_kill()
            for p in proxies.values():
                p.stop()
            team.close()
            print(f"{TRANSPORT}: stopped in {time.monotonic() - t:.1f} s", flush=True)
        t = time.monotonic()
        checks = {rap: subprocess.Popen([RAPTEAM, "journal", "check", p.journal],
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        text=True)  # short, and waited for below
                  for rap, p in proxies.items()}
        for rap, p in proxies.items():
            db = sqlite3.connect(f"file:{p.journal}?mode=ro", uri=True)
            try:
                result = db.execute("PRAGMA integrity_check").fetchall()
            finally:
                db.close()
            check(result == [("ok",)], f"{rap}: PRAGMA integrity_check ok ({result})")
        for rap, c in checks.items():
            out, _ = c.communicate(timeout=30)
            check(c.returncode == 0, f"{rap}: rapteam journal check ({out})")
        print(f"{TRANSPORT}: journals checked in {time.monotonic() - t:.1f} s", flush=True)
        if failures:
            for rap, p in proxies.items():
                errors = [l for l in p.log if '"error"' in l or '"warning"' in l]
                if errors:
                    print(f"--- {rap}: {len(errors)} warnings/errors, the last:\n"
                          + "".join(errors[-5:]))
    print(f"{TRANSPORT}: {time.monotonic() - started:.1f} s in all")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
