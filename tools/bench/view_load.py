"""Benchmark of the episode viewer (efsim view): file size, load time and
frame time in headless Chromium for a 30 s episode with 40 rivals
(yes-high-cautious seed 34: a timeout, the longest an episode runs).

    /usr/bin/python3 tools/bench/view_load.py build/efsim [runs]

Prints the page size, the median over `runs` fresh tabs of the time from
navigation to the page being ready (data parsed, first frame drawn), and the
median time to draw one step (scene, strip, side panel with a DC selected)
over every step of the episode, i.e. the cost of playing it.
"""
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "browser"))
import cdp  # noqa: E402

efsim = sys.argv[1]
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
with tempfile.TemporaryDirectory() as d:
    page = os.path.join(d, "long.html")
    subprocess.run([efsim, "view", "--world", os.path.join(root, "worlds", "t_intersection.xml"), "--env",
                    "yes-high-cautious", "--seed", "34", "--out", page], check=True)
    size = os.path.getsize(page)
    loads, inits, frames = [], [], None
    with cdp.Browser(width=1600, height=900) as b:
        for _ in range(runs):
            p = b.new_page()
            p.goto("file://" + page)
            assert not p.errors, p.errors
            loads.append(p.eval("efsimView.loadMs"))
            inits.append(p.eval("efsimView.initMs"))
        n, rivals = p.eval("[efsimView.runs[0].n, Object.keys(efsimView.runs[0].rinfo).length]")
        dcs = p.eval("Object.keys(efsimView.runs[0].dcs).map(Number)")
        p.eval(f"efsimView.select({dcs[0]})")
        frames = p.eval("(() => { const ts = []; for (let i = 0; i < efsimView.runs[0].n; ++i) {"
                        " const a = performance.now(); efsimView.seek(i); ts.push(performance.now() - a); }"
                        " ts.sort((x, y) => x - y); return [ts[ts.length >> 1], ts[Math.floor(ts.length * 0.95)]]; })()")
print(f"episode: {n} steps ({n * 0.05:.1f} s), {rivals} rivals, {len(dcs)} DCs")
print(f"page: {size / 1e6:.2f} MB")
print(f"load (navigation -> ready), median of {runs}: {statistics.median(loads):.0f} ms "
      f"(script: parse + first frame {statistics.median(inits):.0f} ms)")
print(f"one step drawn: median {frames[0]:.1f} ms, 95th percentile {frames[1]:.1f} ms")
