"""Browser test of `efsim view` (CTest, /usr/bin/python3; exits 77 without Chromium).

Writes the trace of no-low-aggressive seed 8 (an episode in which the ego
collides) and its viewer page, opens the page offline in headless Chromium and
checks: nothing but the page itself is requested, nothing fails or logs an
error; scrubbing to a time shows exactly what `efsim explain --t` prints for
it; clicking a rival in the scene shows exactly what `efsim explain --rival`
prints; the keyboard steps and plays. Then a comparison page of two runs
(MODIA vs always-go, same seed) marks the first differing action.

    viewer_test.py EFSIM SOURCE_DIR WORK_DIR [SCREENSHOT.png]
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

cdp.skip_without_chromium()
efsim, source, work = sys.argv[1:4]
shot = sys.argv[4] if len(sys.argv) > 4 else None
os.makedirs(work, exist_ok=True)
world = os.path.join(source, "worlds", "t_intersection.xml")


def run(*args):
    r = subprocess.run([efsim, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"efsim {' '.join(args)} -> {r.returncode}: {r.stderr}")
    return r.stdout


def check(cond, what):
    if not cond:
        raise SystemExit("FAIL: " + what)


trace = os.path.join(work, "ep8.jsonl")
page_path = os.path.join(work, "ep8.html")
run("trace", "--world", world, "--env", "no-low-aggressive", "--seed", "8", "--out", trace)
run("view", "--trace", trace, "--out", page_path)
with open(trace) as f:
    lines = [json.loads(line) for line in f if line.strip()]
header, steps = lines[0], lines[1:]
check(header["outcome"] == "collision", "no-low-aggressive seed 8 should end in a collision, got " + header["outcome"])

# The moment to look at: the last step a DC decided (the decision that led
# into the collision), and that DC's rival.
decided = [s for s in steps if isinstance(s["ego"]["decided_by"], dict)]
check(decided, "no step was decided by a DC")
focus = decided[-1]
t, rival = focus["t"], focus["ego"]["decided_by"]["dc"]
index = steps.index(focus)

with cdp.Browser(width=1600, height=900) as b:
    p = b.new_page()
    p.goto("file://" + os.path.abspath(page_path))
    check(p.eval("document.body.dataset.ready") == "1", "the page did not finish its setup")
    load_ms = p.eval("efsimView.loadMs")
    print(f"page {os.path.getsize(page_path) / 1024:.0f} KB, {len(steps)} steps, ready {load_ms:.0f} ms after navigation",
          flush=True)
    check(p.requests == 1, f"the page requested {p.requests - 1} resource(s) besides itself")
    check(not p.errors, f"errors on load: {p.errors}")

    # Scrub: the range input, as a user drags it.
    p.eval(f"(() => {{ const s = document.getElementById('scrub'); s.value = '{index}';"
           " s.dispatchEvent(new Event('input', {bubbles: true})); })()")
    check(p.eval("efsimView.state.step") == index, "the scrubber did not move the step")
    want = run("explain", "--trace", trace, "--t", f"{t}")
    got = p.eval("document.getElementById('explain').textContent")
    check(got == want, f"side panel at t = {t} differs from efsim explain --t:\n--- page\n{got}\n--- cli\n{want}")
    check(p.eval(f"document.querySelector('#dclist button[data-rival=\"{rival}\"]').classList.contains('deciding')"),
          f"DC {rival} is not highlighted as the deciding DC")

    # Click the rival in the scene (a real mouse click at its centre).
    xy = p.eval(f"efsimView.rivalClientPoint({rival})")
    check(xy is not None, f"rival {rival} is not in the scene at step {index}")
    p.click_at(*xy)
    check(p.eval("efsimView.state.rival") == rival, f"clicking at {xy} did not select rival {rival}")
    want = run("explain", "--trace", trace, "--rival", str(rival))
    got = p.eval("document.getElementById('explain-rival').textContent")
    check(got == want, f"rival panel differs from efsim explain --rival {rival}:\n--- page\n{got}\n--- cli\n{want}")
    plots = p.eval("document.querySelectorAll('#dcview canvas.plot').length")
    check(plots >= 4, f"{plots} belief plots for the selected DC, want one per factor")

    # Keyboard: one step back and forth, Shift+Right one second, End, play.
    p.key("ArrowLeft")
    check(p.eval("efsimView.state.step") == index - 1, "ArrowLeft did not step back")
    p.key("ArrowRight")
    check(p.eval("efsimView.state.step") == index, "ArrowRight did not step forward")
    p.key("Home")
    check(p.eval("efsimView.state.step") == 0, "Home did not go to the start")
    p.key("+")
    check(p.eval("efsimView.state.speed") == 2, "+ did not double the speed")
    p.key(" ", "Space")
    p.settle(0.5)
    check(p.eval("efsimView.state.playing") and p.eval("efsimView.state.step") > 0, "Space did not play")
    p.key(" ", "Space")
    check(not p.eval("efsimView.state.playing"), "Space did not pause")
    check(not p.errors, f"errors while using the page: {p.errors}")

    # The README's walk-through in two clicks: the collision mark at the end of
    # the timeline, then the rival the ego hit (the one nearest to it there).
    strip = p.eval("(() => { const r = document.querySelector('canvas.strip').getBoundingClientRect();"
                   " return [r.right - 0.5 * r.width / efsimView.runs[0].n, r.top + r.height / 2]; })()")
    p.click_at(*strip)
    check(p.eval("efsimView.state.step") == len(steps) - 1, "clicking the end mark did not seek to the collision")
    last = steps[-1]
    hit = min(last["rivals"], key=lambda r: (r["x"] - last["ego"]["x"]) ** 2 + (r["y"] - last["ego"]["y"]) ** 2)["id"]
    p.click_at(*p.eval(f"efsimView.rivalClientPoint({hit})"))
    check(p.eval("efsimView.state.rival") == hit, f"clicking did not select rival {hit}, the one the ego hit")
    check(p.eval("document.getElementById('explain-rival').textContent") ==
          run("explain", "--trace", trace, "--rival", str(hit)), f"rival {hit}'s panel differs from efsim explain")
    if shot:
        p.screenshot(shot)

    # Comparison: MODIA (prior) and always-go on the same seed of a dense,
    # aggressive environment, where MODIA waits longer.
    a_trace, go = os.path.join(work, "dense.jsonl"), os.path.join(work, "dense_go.jsonl")
    cmp_path = os.path.join(work, "cmp.html")
    for policy, path in (("modia", a_trace), ("always-go", go)):
        run("trace", "--world", world, "--env", "no-high-aggressive", "--seed", "0", "--policy", policy, "--out", path)
    run("view", "--trace", a_trace, "--trace", go, "--label", "modia", "--label", "always-go", "--out", cmp_path)
    with open(a_trace) as f:
        a_steps = [json.loads(line) for line in f if line.strip()][1:]
    with open(go) as f:
        go_steps = [json.loads(line) for line in f if line.strip()][1:]
    first = next((i for i in range(min(len(a_steps), len(go_steps)))
                  if a_steps[i]["ego"]["applied"] != go_steps[i]["ego"]["applied"]), None)
    check(first is not None, "MODIA and always-go should differ on no-high-aggressive seed 0")
    q = b.new_page()
    q.goto("file://" + os.path.abspath(cmp_path))
    check(q.requests == 1 and not q.errors, f"comparison page: requests {q.requests}, errors {q.errors}")
    check(q.eval("document.querySelectorAll('.scene canvas').length") == 2, "the comparison shows two scenes")
    check(f"first differing action: step {first}," in q.eval("document.getElementById('runpick').textContent"),
          f"the comparison does not name step {first} as the first differing action")
    q.click("#gotodiff")
    check(q.eval("efsimView.state.step") == first, "'go there' did not seek to the first difference")
    q.click('#runpick input[value="1"]')
    check(q.eval("efsimView.state.active") == 1, "the run picker did not switch the side panel")
    want = run("explain", "--trace", go, "--t", f"{go_steps[first]['t']}")
    check(q.eval("document.getElementById('explain').textContent") == want, "comparison: run 2's panel differs from efsim explain")
    check(not q.errors, f"errors on the comparison page: {q.errors}")
print("viewer: OK")
