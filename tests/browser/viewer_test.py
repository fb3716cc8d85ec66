#!/usr/bin/python3
"""The viewer in a real browser (headless Chromium through chromium-driver and Selenium).

usage: viewer_test.py COLLBING WORKDIR

Replays a short trace with `collbing view` and follows a short live run of `collbing run
--serve`: plays, pauses and steps, checks the turn counter, that robots are drawn where the
trace puts them, that clicking a robot shows its goal tree as the trace has it at that turn,
that a malformed trace shows a clear error, and that the server refuses paths outside its
files. Screenshots go to WORKDIR (replay.png, live.png, error.png). Exits 77 (skipped) when
Chromium, its driver or Selenium is missing.
"""
import http.client
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

SKIP = 77


def skip(why):
    print(f"SKIPPED: {why}")
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.chrome.service import Service
except ImportError:
    skip("python3-selenium is not installed (tools/setup-debian.sh installs it)")

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver") or (
    "/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
if not CHROMIUM or not DRIVER:
    skip("chromium or chromium-driver is not installed (tools/setup-debian.sh installs them)")

COLLBING, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
COLOURS = {"SearcherAgent": (240, 228, 66), "ACAgent": (204, 121, 167), "BAgent": (86, 180, 233),
           "failed": (160, 160, 160)}
failures = []
procs = []


def check(ok, what):
    line = ("ok:   " if ok else "FAIL: ") + what
    print(line, flush=True)
    with open(os.path.join(WORK, "checks.log"), "a") as log:
        log.write(line + "\n")
    if not ok:
        failures.append(what)
    return ok


def serve(args):
    """Starts collbing with `args`, returns (process, url) once it prints its URL."""
    log = open(os.path.join(WORK, f"server{len(procs)}.log"), "w+")
    p = subprocess.Popen([COLLBING] + args, stdout=subprocess.PIPE, stderr=log, text=True)
    procs.append(p)
    deadline = time.time() + 20
    while time.time() < deadline:
        log.seek(0)
        m = re.search(r"(http://127\.0\.0\.1:\d+/)", log.read())
        if m:
            return p, m.group(1)
        if p.poll() is not None:
            break
        time.sleep(0.05)
    log.seek(0)
    sys.exit(f"collbing {' '.join(args)} printed no URL: {log.read()}")


def read_trace(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def goals_at(records, robot, turn):
    """{instance id: (label, state)} of `robot`'s goal tree after `turn`, from the trace."""
    goals = {}
    for r in records:
        if r["turn"] > turn:
            break
        if r["type"] == "goal" and r["robot"] == robot:
            if "goal" in r:
                goals[r["id"]] = [r["goal"], r["state"]]
            else:
                goals[r["id"]][1] = r["state"]
    return goals


def viewer(driver):
    return driver.execute_script("const v = window.collbingViewer; return v ? "
                                 "{ready: v.ready, error: v.error, turn: v.turn, playing: v.playing,"
                                 " maxTurn: v.maxTurn, robots: v.robots, selected: v.selected} : null")


def wait_for(driver, cond, what, timeout=30):
    deadline = time.time() + timeout
    while time.time() < deadline:
        v = viewer(driver)
        if v is not None and cond(v):
            return v
        time.sleep(0.05)
    check(False, f"timed out waiting for {what}: {viewer(driver)}")
    raise SystemExit(finish(None))


def click(driver, button_id):
    driver.find_element(By.ID, button_id).click()


def pixel(driver, x, y):
    """The canvas colour at world point (x, y)."""
    return driver.execute_script("""
        const [px, py] = window.collbingViewer.toScreen(arguments[0], arguments[1]);
        const c = document.getElementById('arena');
        const d = window.devicePixelRatio || 1;
        const p = c.getContext('2d').getImageData(Math.round(px * d), Math.round(py * d), 1, 1).data;
        return [p[0], p[1], p[2]];""", x, y)


def robots_drawn_where_traced(driver, records, turn):
    poses = [r for r in records if r["type"] == "poses" and r["turn"] == turn]
    if not check(len(poses) == 1, f"the trace has a poses record at turn {turn}"):
        return
    v = viewer(driver)
    pose = poses[0]["robots"]
    scene = next(r for r in records if r["type"] == "scene")
    radius = scene["robot_radius"]
    worst = 0.0
    for i, r in enumerate(v["robots"]):
        worst = max(worst, abs(r["x"] - pose[3 * i] / 1000), abs(r["y"] - pose[3 * i + 1] / 1000))
    check(worst < 1e-9, f"all {len(v['robots'])} robots at their traced positions at turn {turn} "
          f"(largest error {worst} m)")
    # Labels and message lines off, so that only the discs are sampled; 8 points at 0.7 radius
    # round each traced centre, most of which miss the heading tick and a failure's cross.
    for box in ("show-labels", "show-messages"):
        if driver.find_element(By.ID, box).is_selected():
            click(driver, box)
    time.sleep(0.2)
    wrong = []
    for r in v["robots"]:
        want = COLOURS["failed" if r["failed"] else r["type"]]
        hits = 0
        for k in range(8):
            a = k * math.pi / 4 + math.pi / 8
            got = pixel(driver, r["x"] + 0.7 * radius * math.cos(a), r["y"] + 0.7 * radius * math.sin(a))
            hits += max(abs(c - w) for c, w in zip(got, want)) <= 12
        # A failed robot's cross and heading tick can cover three of the eight points,
        # depending on its heading; a live robot's tick covers at most two.
        if hits < (5 if r["failed"] else 6):
            wrong.append((r["name"], hits))
    check(not wrong, f"the canvas shows each of the {len(v['robots'])} robots in its colour at its "
          f"traced position{': ' + str(wrong) if wrong else ''}")
    for box in ("show-labels", "show-messages"):
        click(driver, box)


def click_robot(driver, name, records, turn):
    v = viewer(driver)
    r = next(r for r in v["robots"] if r["name"] == name)
    canvas = driver.find_element(By.ID, "arena")
    px, py = driver.execute_script("return window.collbingViewer.toScreen(arguments[0], arguments[1])",
                                   r["x"], r["y"])
    size = canvas.size
    ActionChains(driver).move_to_element_with_offset(
        canvas, int(px - size["width"] / 2), int(py - size["height"] / 2)).click().perform()
    v = wait_for(driver, lambda v: v["selected"][0] == name, f"{name} to be selected", 5)
    shown = driver.execute_script("""
        const out = {};
        for (const el of document.querySelectorAll('#org-a .goals .g')) {
          out[el.dataset.goal] = [el.childNodes[0].textContent.trim(), el.querySelector('.st').textContent];
        }
        return out;""")
    want = {str(k): v for k, v in goals_at(records, name, turn).items()}
    check(len(want) > 0 and shown == want,
          f"clicking {name} shows its goal tree at turn {turn} ({len(want)} goals, states "
          f"{sorted(set(s for _, s in want.values()))})" +
          ("" if shown == want else f": page {shown} != trace {want}"))


def labels_apart(driver, selected, what):
    """The robot labels drawn do not overlap, the selected robot's comes first, and each sits
    next to its robot."""
    boxes = driver.execute_script("return window.collbingViewer.labels()")
    v = viewer(driver)
    overlaps = [(a["robot"], b["robot"]) for n, a in enumerate(boxes) for b in boxes[n + 1:]
                if a["x"] < b["x"] + b["w"] and b["x"] < a["x"] + a["w"]
                and a["y"] < b["y"] + b["h"] and b["y"] < a["y"] + a["h"]]
    far = []
    for b in boxes:
        r = next(r for r in v["robots"] if r["name"] == b["robot"])
        px, py = driver.execute_script(
            "return window.collbingViewer.toScreen(arguments[0], arguments[1])", r["x"], r["y"])
        gap_x = max(b["x"] - px, px - (b["x"] + b["w"]), 0)
        gap_y = max(b["y"] - py, py - (b["y"] + b["h"]), 0)
        if gap_x > 30 or gap_y > 30:
            far.append(b["robot"])
    check(len(boxes) == len(v["robots"]) and not overlaps and not far
          and boxes[0]["robot"] == selected,
          f"{what}: {len(boxes)} labels for {len(v['robots'])} robots, none overlapping "
          f"({overlaps}), each next to its robot ({far}), {selected}'s first")


def finish(driver):
    if driver is not None:
        driver.quit()
    for p in procs:
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all browser checks passed")
    return 0


def main():
    open(os.path.join(WORK, "checks.log"), "w").close()
    trace = os.path.join(WORK, "short.jsonl")
    subprocess.run([COLLBING, "run", "--max-turns", "400", "--loss", "0.2", "--fail", "ac1@150",
                    "--trace", trace], stdout=subprocess.DEVNULL, check=False)
    records = read_trace(trace)
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1500,900", "--force-device-scale-factor=1"]:
        options.add_argument(a)
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    driver.set_page_load_timeout(30)

    # --- replay ---
    _, url = serve(["view", trace, "--port", "0"])
    conn = http.client.HTTPConnection("127.0.0.1", int(url.rsplit(":", 1)[1].strip("/")))
    conn.request("GET", "/../CMakeLists.txt")
    res = conn.getresponse()
    check(res.status == 403, f"the server refuses /../ paths (status {res.status})")
    res.read()
    conn.request("GET", "/%2e%2e/%2e%2e/etc/passwd")
    res = conn.getresponse()
    check(res.status == 403, f"the server refuses encoded /%2e%2e/ paths (status {res.status})")
    res.read()
    driver.get(url)
    v = wait_for(driver, lambda v: v.get("ready"), "the replay to load")
    check(v["turn"] == 0 and v["maxTurn"] == records[-1]["turn"],
          f"the replay starts at turn 0 of {v['maxTurn']}")
    driver.find_element(By.CSS_SELECTOR, "#speed option[value='2']").click()
    click(driver, "play")
    v = wait_for(driver, lambda v: v["turn"] >= 5, "play to advance the turn", 10)
    click(driver, "pause")
    wait_for(driver, lambda v: not v["playing"], "the replay to pause", 5)
    time.sleep(0.2)
    paused = viewer(driver)["turn"]
    time.sleep(0.5)
    check(viewer(driver)["turn"] == paused and paused > 0,
          f"play advanced to turn {paused} and pause holds it")
    click(driver, "step")
    wait_for(driver, lambda v: v["turn"] != paused, "step to move the replay", 5)
    time.sleep(0.3)
    check(viewer(driver)["turn"] == paused + 1, "step advances exactly one turn")
    click(driver, "next-failure")
    fail_turn = next(r["turn"] for r in records if r["type"] == "fail")
    v = wait_for(driver, lambda v: v["turn"] != paused + 1, "'next failure' to move the replay", 5)
    ac1 = next(r for r in v["robots"] if r["name"] == "ac1")
    check(v["turn"] == fail_turn and ac1["failed"],
          f"'next failure' jumps to turn {fail_turn}, where ac1 is shown failed")
    driver.execute_script("window.collbingViewer.seek(200)")
    wait_for(driver, lambda v: v["turn"] == 200, "the page to show turn 200", 5)
    robots_drawn_where_traced(driver, records, 200)
    click_robot(driver, "searcher1", records, 200)
    time.sleep(0.2)
    labels_apart(driver, "searcher1", "replay at turn 200")
    driver.save_screenshot(os.path.join(WORK, "replay.png"))

    # --- a malformed trace ---
    bad = os.path.join(WORK, "malformed.jsonl")
    with open(trace) as f, open(bad, "w") as out:
        out.write(f.readline())
        out.write(f.readline())
        out.write('{"turn":1,"type":"send",\n')
    _, bad_url = serve(["view", bad, "--port", "0"])
    driver.get(bad_url)
    v = wait_for(driver, lambda v: v.get("error"), "the malformed trace's error", 10)
    banner = driver.find_element(By.ID, "error")
    check(banner.is_displayed() and "line 3: not JSON" in banner.text,
          f"a malformed trace shows a clear error on the page: '{banner.text}'")
    driver.save_screenshot(os.path.join(WORK, "error.png"))

    # --- live ---
    live, live_url = serve(["run", "--serve", "0", "--max-turns", "300", "--linger", "60", "--json"])
    driver.get(live_url)
    v = wait_for(driver, lambda v: v.get("ready"), "the live run's scene")
    time.sleep(0.5)
    check(viewer(driver)["turn"] == 0, "the live run waits at turn 0 for Start")
    driver.find_element(By.CSS_SELECTOR, "#speed option[value='10']").click()
    click(driver, "play")
    wait_for(driver, lambda v: v["turn"] >= 15, "the live run to advance", 15)
    click(driver, "pause")
    wait_for(driver, lambda v: not v["playing"], "the live run to pause", 5)
    time.sleep(0.4)
    held = viewer(driver)["turn"]
    time.sleep(0.6)
    check(viewer(driver)["turn"] == held and held >= 15,
          f"the live run advanced to turn {held} and pause holds it")
    click(driver, "step")
    wait_for(driver, lambda v: v["turn"] == held + 1, "step to take one live turn", 5)
    time.sleep(0.5)
    check(viewer(driver)["turn"] == held + 1, "a live step takes exactly one turn")
    driver.find_element(By.CSS_SELECTOR, "#speed option[value='0']").click()
    click(driver, "play")
    wait_for(driver, lambda v: v["turn"] == 300, "the live run to reach turn 300", 60)
    time.sleep(0.5)
    live.terminate()
    out, _ = live.communicate(timeout=20)
    summary = json.loads(out)
    plain = json.loads(subprocess.run([COLLBING, "run", "--max-turns", "300", "--json"],
                                      capture_output=True, text=True).stdout)
    check(summary["trace_hash"] == plain["trace_hash"] and summary["turns"] == plain["turns"],
          f"the watched run has the plain run's trace hash ({summary['trace_hash']})")
    plain_trace = os.path.join(WORK, "live_same.jsonl")
    subprocess.run([COLLBING, "run", "--max-turns", "300", "--trace", plain_trace],
                   stdout=subprocess.DEVNULL)
    live_records = read_trace(plain_trace)
    robots_drawn_where_traced(driver, live_records, 300)
    click_robot(driver, "ac2", live_records, 300)
    time.sleep(0.2)
    labels_apart(driver, "ac2", "live run at turn 300")
    driver.save_screenshot(os.path.join(WORK, "live.png"))
    return finish(driver)


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SystemExit:
        raise
    except BaseException:
        finish(None)
        raise
