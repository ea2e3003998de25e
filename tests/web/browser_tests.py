#!/usr/bin/env python3
"""Browser tests of rapteam's pages (issue 15) in headless Chromium, through chromedriver.

    browser_tests.py --rapteam PATH [--screenshots DIR] TEST

TEST is one of the functions below whose name starts with test_ (without the prefix). Each starts
its own rapteam process on a free port (port 0, read back from the address it prints) and its own
browser; every wait is a bounded wait for a condition. Exits 0 on success, 1 on failure and 77
(CTest's SKIP_RETURN_CODE) when Chromium or chromedriver is not installed.
"""

import argparse
import os
import sys
import tempfile
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from webdriver import Browser, Program, find_browser, wait_for  # noqa: E402

CHIEF_URL = r"http://127\.0\.0\.1:\d+/chief\.html\?token=[0-9a-f]+"
VOTE_URL = r"http://127\.0\.0\.1:\d+/vote\.html\?token=[0-9a-f]+"
WAIT = 60  # seconds: generous for a loaded CI machine; a passing test waits far less


def chief(args, *extra):
    return Program([args.rapteam, "run", "--chief=web", "--no-db", "--steps", "200", *extra])


def shot(args, browser, name):
    if args.screenshots:
        browser.screenshot(os.path.join(args.screenshots, name))


def test_chief_assigns(args, browser):
    """The console loads, shows a pending task, and choosing a brigade assigns it: the chief's
    proxy then names that brigade as the role's holder."""
    run = chief(args)  # no --pace: the run waits for him while a task is unanswered
    try:
        browser.get(run.address(CHIEF_URL))
        task = wait_for(lambda: browser.js(
            "const t = document.querySelector('.task'); return t ? t.dataset.task : null;"),
            WAIT, "a pending task on the console")
        browser.js("document.querySelector('.task[data-task=\"' + arguments[0] + '\"] button.open').click();", task)
        brigade = wait_for(lambda: browser.js(
            "const r = document.querySelector('.task[data-task=\"' + arguments[0] + '\"] tr[data-brigade]');"
            "return r ? r.dataset.brigade : null;", task), WAIT, "the task's capable brigades")
        distance = browser.js(
            "return document.querySelector('.task tr[data-brigade] td:nth-child(2)').textContent;")
        assert distance.endswith(" m") or distance == "?", distance
        # A scenario without a camera: the state says so and the map draws no frame.
        assert browser.js("return window.rapteamState.camera === null;")
        assert browser.js("return document.getElementById('camera-frame') === null;")
        shot(args, browser, "web-chief.png")
        browser.js("document.querySelector('.task[data-task=\"' + arguments[0] + '\"] "
                   "tr[data-brigade=\"' + arguments[1] + '\"] button.assign').click();", task, brigade)
        holder = wait_for(lambda: browser.js(
            "const r = document.querySelector('#decisions tr[data-task=\"' + arguments[0] + '\"]');"
            "return r && r.dataset.holder ? r.dataset.holder : null;", task),
            WAIT, f"the chief's proxy to name the holder of {task}")
        assert holder == brigade, f"{task}: assigned {brigade}, the proxy says {holder} holds it"
    finally:
        run.stop()


def test_chief_task_taken_back_at_timeout(args, browser):
    """A task the chief leaves unanswered is taken back by his proxy at its timeout, with a
    countdown first, and the page says so."""
    run = chief(args, "--pace", "0.05", "--chief-timeout", "60")
    try:
        browser.get(run.address(CHIEF_URL))
        countdown = wait_for(lambda: browser.text(".countdown"), WAIT, "a task's countdown")
        assert "taken back by your proxy in" in countdown, countdown
        notice = wait_for(lambda: browser.js(
            "return [...document.querySelectorAll('#notices li')].map(l => l.textContent)"
            ".find(t => t.includes('was taken back by your proxy at its timeout')) || null;"),
            WAIT, "the notice that a task was taken back")
        assert "60 s without an assignment" in notice, notice
    finally:
        run.stop()


def test_chief_refuses_bad_input(args, browser):
    """A task id that does not exist and a brigade that cannot take the task are refused, with
    the reason shown on the page."""
    run = chief(args)
    try:
        browser.get(run.address(CHIEF_URL))
        wait_for(lambda: browser.js("return window.rapteamApi && document.getElementById('status').textContent === 'connected';"),
                 WAIT, "the console to connect")
        browser.js("rapteamApi.send({type: 'assign', task: 'No Such Plan/Primary', brigade: 'brigade-1'});")
        refusal = wait_for(lambda: browser.js(
            "const r = document.getElementById('refusal'); return r.hidden ? null : r.textContent;"),
            WAIT, "the refusal of an unknown task")
        assert "there is no pending task 'No Such Plan/Primary'" in refusal, refusal
        task = wait_for(lambda: browser.js(
            "const t = document.querySelector('.task'); return t ? t.dataset.task : null;"),
            WAIT, "a pending task")
        browser.js("rapteamApi.send({type: 'assign', task: arguments[0], brigade: 'paramedic-1'});", task)
        wait_for(lambda: "cannot take" in (browser.text("#refusal") or ""), WAIT,
                 "the refusal of a unit that cannot take the task")
    finally:
        run.stop()


def test_sign_in_refused(args, browser):
    """A page without the token, or with a wrong one, sees nothing: the server answers 401 and
    its WebSocket cannot open."""
    run = chief(args)
    try:
        url = run.address(CHIEF_URL)
        base = url.split("?")[0]
        browser.get(base)
        assert "This page has no token." in browser.text("#refusal")
        assert browser.js("return document.getElementById('tasks') === null;")
        browser.get(base + "?token=0123456789abcdef0123456789abcdef")
        assert "The token is wrong." in browser.text("#refusal")
        assert browser.js("return document.getElementById('map') === null;")
        browser.get(url)
        wait_for(lambda: browser.text("#status") == "connected", WAIT, "the signed-in page")
        outcome = browser.cmd("POST", "/execute/async", {"script": """
            const done = arguments[arguments.length - 1];
            const ws = new WebSocket('ws://' + location.host + '/ws?token=wrong');
            ws.onopen = () => done('open');
            ws.onerror = () => done('refused');""", "args": []})
        assert outcome == "refused", outcome
    finally:
        run.stop()


def http_status(url):
    try:
        with urllib.request.urlopen(url, timeout=WAIT) as response:
            return response.status
    except urllib.error.HTTPError as e:
        return e.code


def test_chief_roster_token_signs_in(args, browser):
    """The chief's token from his roster entry (the scenario's ChiefTokenFile, given to him as
    <Web TokenFile>) signs in; another token is refused; the printed address never carries it."""
    token = "r0ster0token0for0the0chief0only"
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "chief.token"), "w") as f:
            f.write(token + "\n")
        scenario = os.path.join(tmp, "scenario.xml")
        with open(scenario, "w") as f:
            f.write('<Scenario Name="roster token" Seed="1" Steps="200">'
                    '<City BlocksX="4" BlocksY="2" Generate="false" RefugeCount="0">'
                    '<Building Block="1 0" Lot="0 0" Area="144" Floors="1" Material="wood"/>'
                    '</City><Civilians Count="0"/><Team Brigades="2" Robots="0" Paramedics="0"/>'
                    '<Ignition Step="0" Block="1 0" Lot="0 0"/>'
                    '<Coordination Chief="web" ChiefTokenFile="chief.token"/></Scenario>')
        run = Program([args.rapteam, "run", scenario, "--chief=web", "--no-db"])
        try:
            address = run.address(r"http://127\.0\.0\.1:\d+/chief\.html\?token=\S+")
            assert token not in "".join(run.lines), "the roster's token was printed"
            base = address.split("?")[0]
            assert http_status(base + "?token=" + token) == 200
            assert http_status(base + "?token=0123456789abcdef0123456789abcdef") == 401
            assert http_status(base) == 401
        finally:
            run.stop()


def test_team_view_shows_plans_and_holders(args, browser):
    """The team view shows the chief's proxy's plans, their members and their roles' holders."""
    run = chief(args, "--pace", "0.05")
    try:
        url = run.address(CHIEF_URL).replace("/chief.html", "/team.html")
        browser.get(url)
        plan = wait_for(lambda: browser.js(
            "const r = [...document.querySelectorAll('#plans tbody tr')].find(r => r.dataset.holders);"
            "return r ? [r.dataset.plan, r.dataset.holders] : null;"), WAIT,
            "a plan with a holder in the team view")
        assert plan[0] and plan[1], plan
        shot(args, browser, "web-team.png")
    finally:
        run.stop()


SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "plans", "rescue",
                         "scenarios")


def test_chief_map_shows_camera_frame(args, browser):
    """With a camera over the city (the scenario's <Camera>), the state the console receives
    carries the director's latest frame, inside the city, and the map draws it."""
    run = Program([args.rapteam, "run", os.path.join(SCENARIOS, "city-camera.xml"),
                   "--chief=web", "--no-db", "--steps", "200", "--pace", "0.05"])
    try:
        browser.get(run.address(CHIEF_URL))
        frame = wait_for(lambda: browser.js(
            "const s = window.rapteamState; return s && s.camera ? s.camera : null;"),
            WAIT, "the camera's frame in the console's state")
        assert 0 <= frame["x"] <= 2500 and 0 <= frame["y"] <= 1000, frame
        assert 25 <= frame["z"] <= 100, frame
        # A 4:3 frame of size z is 4z x 3z m around its centre.
        assert abs(frame["xmax"] - frame["xmin"] - 4 * frame["z"]) < 1e-6, frame
        assert abs(frame["ymax"] - frame["ymin"] - 3 * frame["z"]) < 1e-6, frame
        assert abs((frame["xmin"] + frame["xmax"]) / 2 - frame["x"]) < 1e-6, frame
        wait_for(lambda: browser.js(
            "const r = document.querySelector('#map #camera-frame');"
            "return r && Number(r.getAttribute('width')) > 0;"), WAIT, "the frame on the map")
        shot(args, browser, "web-chief-camera.png")
    finally:
        run.stop()


PROXY_PLANS = """<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"></Id></Team>
  <Precondition><Key Name="location" Type="Input"></Key><Key Name="extinguished" Value="False"></Key></Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Type="True"></Key></Postcondition>
  <Role Name="FightFire" Label="Primary"></Role>
</TeamPlanTemplate>
"""


def test_proxy_serves_its_team_view(args, browser):
    """`rapteam proxy --web-port 0` serves its first proxy's team view, read-only, signed in with
    the token of the RAP's roster <Web TokenFile> (never printed); another token is refused; the
    view shows the plan, its holder and the allocation task's asked set."""
    token = "pr0xy0view0token"
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "b1.token"), "w") as f:
            f.write(token + "\n")
        os.mkdir(os.path.join(tmp, "plans"))
        with open(os.path.join(tmp, "plans", "fight.xml"), "w") as f:
            f.write(PROXY_PLANS)
        with open(os.path.join(tmp, "team.xml"), "w") as f:
            f.write('<Roster><Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>'
                    '<Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">'
                    '<Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/>'
                    '<Web TokenFile="b1.token"/></Rap>'
                    '<Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">'
                    '<Member Team="Response Team"/><Capability Name="FightFire" Value="0.6"/></Rap>'
                    '</Roster>')
        run = Program([args.rapteam, "proxy", "--roster", os.path.join(tmp, "team.xml"),
                       "--plans", os.path.join(tmp, "plans"), "--proxy", "brigade-1",
                       "--proxy", "brigade-2", "--transport", "memory", "--web-port", "0",
                       "--duration", str(2 * WAIT),
                       "--sense", "0.2:brigade-1:Fire:b3:location=b3,extinguished=false"])
        try:
            address = run.address(
                r"http://127\.0\.0\.1:\d+/team\.html\?proxy=brigade-1&token=\S+")
            assert token not in "".join(run.lines), "the roster's token was printed"
            base = address.split("?")[0]
            assert http_status(base + "?token=0123456789abcdef") == 401
            assert http_status(base) == 401
            browser.get(base + "?token=" + token)
            plan = wait_for(lambda: browser.js(
                "const r = [...document.querySelectorAll('#plans tbody tr')].find(r => r.dataset.holders);"
                "return r ? [r.dataset.plan, r.dataset.holders] : null;"), WAIT,
                "the plan and its holder in the proxy's team view")
            assert plan[0] == "Fight Fire[location=b3]", plan
            assert browser.text("#proxy") == "brigade-1"
            asked = browser.js("return [...document.querySelectorAll('#tasks thead th')]"
                               ".map(t => t.textContent).includes('asked');")
            assert asked, "the tasks table has no asked column"
            refused = browser.cmd("POST", "/execute/async", {"script": """
                const done = arguments[arguments.length - 1];
                const ws = new WebSocket('ws://' + location.host + '/ws?token=' + arguments[0]);
                ws.onopen = () => ws.send(JSON.stringify({type: 'assign', task: 'x'}));
                ws.onmessage = (e) => { const m = JSON.parse(e.data);
                                        if (m.type === 'refused') done(m.message); };
                setTimeout(() => done(null), 20000);""", "args": [token]})
            assert refused == "the team view is read-only", refused
        finally:
            run.stop()


def proxy_team(tmp, rosters_extra=""):
    os.mkdir(os.path.join(tmp, "plans"))
    with open(os.path.join(tmp, "plans", "fight.xml"), "w") as f:
        f.write(PROXY_PLANS)
    with open(os.path.join(tmp, "team.xml"), "w") as f:
        f.write('<Roster><Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>'
                '<Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">'
                '<Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/></Rap>'
                '<Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">'
                '<Member Team="Response Team"/><Capability Name="FightFire" Value="0.6"/></Rap>'
                + rosters_extra + '</Roster>')


def test_proxy_team_view_of_each_proxy(args, browser):
    """`rapteam proxy --web-port` serves the view of every proxy it runs (team.html?proxy=ID),
    fed by its events: the last messages show, and a plan that starts later appears on the open
    page without a reload; a proxy not run there is refused with a did-you-mean."""
    with tempfile.TemporaryDirectory() as tmp:
        proxy_team(tmp)
        run = Program([args.rapteam, "proxy", "--roster", os.path.join(tmp, "team.xml"),
                       "--plans", os.path.join(tmp, "plans"), "--proxy", "brigade-1",
                       "--proxy", "brigade-2", "--transport", "memory", "--web-port", "0",
                       "--duration", str(2 * WAIT),
                       "--sense", "0.2:brigade-1:Fire:b3:location=b3,extinguished=false",
                       "--sense", "4:brigade-1:Fire:b4:location=b4,extinguished=false"])
        try:
            run.address(r"team view of brigade-1: http://127\.0\.0\.1:\d+/team\.html\?proxy=brigade-1&token=[0-9a-f]+")
            url = run.address(r"http://127\.0\.0\.1:\d+/team\.html\?proxy=brigade-2&token=[0-9a-f]+")
            browser.get(url)
            wait_for(lambda: browser.text("#proxy") == "brigade-2", WAIT, "brigade-2's view")
            links = browser.js("return [...document.querySelectorAll('#proxies a')].map(a => a.dataset.proxy);")
            assert links == ["brigade-1", "brigade-2"], links
            plan = wait_for(lambda: browser.js(
                "const r = [...document.querySelectorAll('#plans tbody tr')]"
                ".find(r => r.dataset.plan === 'Fight Fire[location=b3]');"
                "return r ? r.dataset.plan : null;"), WAIT, "brigade-2's plan of b3")
            assert plan
            messages = wait_for(lambda: browser.text("#messages"), WAIT, "brigade-2's last messages")
            assert "brigade-1 -> brigade-2" in messages, messages
            # b4 burns at 4 s: brigade-2's proxy hears of it, and the open page is sent the change.
            wait_for(lambda: browser.js(
                "return [...document.querySelectorAll('#plans tbody tr')]"
                ".some(r => r.dataset.plan === 'Fight Fire[location=b4]');"), WAIT,
                "the plan of b4, pushed to the open page")
            browser.get(url.replace("proxy=brigade-2", "proxy=brigade-3"))
            refusal = wait_for(lambda: browser.js(
                "const r = document.getElementById('refusal'); return r.hidden ? null : r.textContent;"),
                WAIT, "the refusal of a proxy not run here")
            assert "no proxy 'brigade-3' runs here; did you mean 'brigade-1'?" in refusal, refusal
        finally:
            run.stop()


CROWD_PLANS = """<TeamPlanTemplate Name="Decide Direction">
  <Team><Id Name="Response Team"/></Team>
  <Precondition Class="Step"><Key Name="step" Type="Input"/><Key Name="decided" Value="false"/></Precondition>
  <Postcondition Type="achieved" Class="Consensus"><Key Name="decided" Value="true"/></Postcondition>
  <Role Name="DecideDirection" Priority="0.9"/>
</TeamPlanTemplate>
"""


def test_crowd_proxy_serves_its_voting_page(args, browser):
    """`rapteam proxy --crowd-web-port 0` serves the voting page of the crowd RAP it runs, signed
    in with the crowd's roster <Web TokenFile>: the period its proxy opened for the role shows
    with its question, a click is a vote the crowd RAP counts, and the votel reaches a second
    page."""
    token = "cr0wd0v0ters0token"
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "crowd.token"), "w") as f:
            f.write(token + "\n")
        proxy_team(tmp, '<Rap Id="audience" Kind="person" Adapter="sdv.crowd">'
                        '<Member Team="Response Team"/><Capability Name="DecideDirection" Value="1"/>'
                        '<Parameter Name="period" Value="' + str(2 * WAIT) + '"/>'
                        '<Web TokenFile="crowd.token"/></Rap>')
        with open(os.path.join(tmp, "plans", "decide.xml"), "w") as f:
            f.write(CROWD_PLANS)
        run = Program([args.rapteam, "proxy", "--roster", os.path.join(tmp, "team.xml"),
                       "--plans", os.path.join(tmp, "plans"), "--proxy", "audience",
                       "--transport", "memory", "--crowd-web-port", "0",
                       "--duration", str(3 * WAIT),
                       "--sense", "0.2:audience:Step:s1:step=1,decided=false"])
        try:
            address = run.address(r"voting page of audience: http://127\.0\.0\.1:\d+/vote\.html\?token=\S+")
            assert token not in "".join(run.lines), "the roster's token was printed"
            base = address.split(": ", 1)[1].split("?")[0]
            assert http_status(base + "?token=0123456789abcdef") == 401
            url = base + "?token=" + token
            first = browser.handle()
            browser.get(url)
            question = wait_for(lambda: (browser.text("#question") or "").startswith("DecideDirection")
                                and browser.text("#question"), WAIT, "the crowd's question")
            assert "Decide Direction[step=1]" in question, question
            assert "left to vote" in wait_for(lambda: browser.text("#countdown"), WAIT, "the countdown")
            second = browser.new_tab()
            browser.switch(second)
            browser.get(url)
            wait_for(lambda: (browser.text("#question") or "").startswith("DecideDirection"), WAIT,
                     "the second page")
            browser.switch(first)
            voter = browser.js("return document.getElementById('voter').value;")
            browser.click("#board")
            wait_for(lambda: browser.js("return window.rapteamVotes.sent[1];"), WAIT, "the vote")
            browser.switch(second)
            wait_for(lambda: browser.js("return window.rapteamVotes.seen[arguments[0]];", voter),
                     WAIT, "the votel on the second page")
            wait_for(lambda: browser.js("return document.getElementById('majority') !== null;"),
                     WAIT, "the majority region on the second page")
            browser.js("rapteamApi.send({type: 'vote', x: -5, y: 10});")
            refusal = wait_for(lambda: browser.js(
                "const r = document.getElementById('refusal'); return r.hidden ? null : r.textContent;"),
                WAIT, "the refusal of a vote off the image")
            assert "must lie on the image" in refusal, refusal
        finally:
            run.stop()


def test_vote_votel_reaches_another_page(args, browser):
    """The voting page loads; a click places a votel that appears on a second page within a
    second; the majority region is drawn; an out-of-range vote is refused on the page."""
    with tempfile.TemporaryDirectory() as tmp:
        image = os.path.join(tmp, "picture.svg")
        with open(image, "w") as f:
            f.write('<svg xmlns="http://www.w3.org/2000/svg" width="320" height="240">'
                    '<rect width="320" height="240" fill="#cde"/>'
                    '<circle cx="160" cy="120" r="60" fill="#fa4"/></svg>')
        run = Program([args.rapteam, "vote", "--image", image, "--question", "Where is the sun?",
                       "--duration", "60", "--no-db"])
        try:
            url = run.address(VOTE_URL)
            first = browser.handle()
            browser.get(url)
            second = browser.new_tab()
            browser.switch(second)
            browser.get(url)
            wait_for(lambda: browser.text("#question") == "Where is the sun?", WAIT, "the second page")
            browser.switch(first)
            wait_for(lambda: browser.text("#question") == "Where is the sun?", WAIT, "the first page")
            assert "left to vote" in wait_for(lambda: browser.text("#countdown"), WAIT, "the countdown")
            voter = browser.js("return document.getElementById('voter').value;")
            browser.click("#board")
            sent = wait_for(lambda: browser.js("return window.rapteamVotes.sent[1];"), WAIT, "the vote")
            browser.switch(second)
            seen = wait_for(lambda: browser.js("return window.rapteamVotes.seen[arguments[0]];", voter),
                            WAIT, "the votel on the second page")
            assert browser.js("return document.querySelector('#votels rect.votel[data-voter=\"' + arguments[0] + '\"]') !== null;", voter)
            latency_ms = seen - sent
            print(f"vote to second page: {latency_ms} ms")
            assert latency_ms < 1000, f"the votel took {latency_ms} ms to reach the second page"
            wait_for(lambda: browser.js("return document.getElementById('majority') !== null;"),
                     WAIT, "the majority region on the second page")
            browser.js("rapteamApi.send({type: 'vote', x: -5, y: 10});")
            refusal = wait_for(lambda: browser.js(
                "const r = document.getElementById('refusal'); return r.hidden ? null : r.textContent;"),
                WAIT, "the refusal of a vote off the image")
            assert "must lie on the image" in refusal, refusal
            browser.switch(first)
            wait_for(lambda: browser.js("return document.getElementById('majority') !== null;"),
                     WAIT, "the majority region on the first page")
            shot(args, browser, "web-vote.png")
        finally:
            run.stop()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rapteam", required=True)
    parser.add_argument("--screenshots")
    parser.add_argument("test")
    args = parser.parse_args()
    found = find_browser()
    if found is None:
        print("SKIPPED: Chromium or chromedriver is not installed (scripts/install-deps.sh "
              "installs chromium and chromium-driver)")
        return 77
    test = globals().get("test_" + args.test)
    if test is None:
        print(f"no test '{args.test}'")
        return 2
    browser = Browser(*found)
    try:
        test(args, browser)
    finally:
        browser.quit()
    print(f"{args.test}: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
