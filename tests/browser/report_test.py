"""Browser test of the experiment report: headless Chromium loads the page
offline (file://), every image and video loads with no failed request, the
charts are there, a "prior" method row shows up (the report lists whatever
methods the results hold), and a screenshot is not blank.

    /usr/bin/python3 tests/browser/report_test.py path/to/efsim
Exit 0 pass, 1 fail, 77 skipped (no Chromium)."""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

TABLE = """holdout,method,effort,n,collision_risk_mean,collision_risk_std,discomfort_mean,discomfort_std,time_taken_mean,time_taken_std,goals,collisions,deadlocks,timeouts,paper_collision_risk_mean,paper_collision_risk_std
yes-low-normal,prior,0,10,0.50,0.10,0.40,0.05,0.60,0.10,10,0,0,0,,
yes-low-normal,experience-filter,3,10,0.30,0.05,0.35,0.04,0.50,0.08,10,0,0,0,0.25,0.05
yes-low-normal,experience-filter,6,10,0.28,0.05,0.33,0.04,0.48,0.08,10,0,0,0,0.22,0.04
yes-low-normal,entire-dataset,3,10,0.40,0.05,0.37,0.04,0.55,0.08,10,0,0,0,0.35,0.05
yes-low-normal,entire-dataset,6,10,0.39,0.05,0.36,0.04,0.54,0.08,10,0,0,0,0.33,0.05
yes-low-normal,explicit-training,0,10,0.20,0.04,0.30,0.03,0.45,0.05,10,0,0,0,0.18,0.03
"""


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit PNG, unfiltered."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8, "8-bit PNG expected"
            bpp = {2: 3, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride, rows, prev = w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


TINY = """<experiment>
  <world file='{world}'/>
  <training environments='no-low-normal,yes-high-aggressive,no-high-cautious' seeds='0..3'/>
  <evaluation holdout='no-low-normal' efforts='1,2' trials='2'/>
  <statistics bootstrap_samples='50'/>
</experiment>
"""


def check_real_report(efsim, tmp):
    """A real (tiny) experiment's report: sample-episode sheets and videos per method."""
    world = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "worlds", "t_intersection.xml")
    cfg = os.path.join(tmp, "tiny.xml")
    with open(cfg, "w") as f:
        f.write(TINY.format(world=os.path.abspath(world)))
    res = os.path.join(tmp, "res")
    r = subprocess.run([efsim, "experiment", "--quiet", "--jobs", "2", "--config", cfg, "--out", res],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with cdp.Browser(width=1400, height=1000) as b:
        page = b.new_page()
        page.goto("file://" + os.path.join(res, "report.html"))
        page.eval("Promise.all([...document.querySelectorAll('video')].map(v => v.readyState >= 1 ? 0 :"
                  " new Promise(ok => { v.onloadedmetadata = ok; v.onerror = ok; setTimeout(ok, 5000); })))",
                  await_promise=True)
        page.settle(0.3)
        assert not page.errors, page.errors
        images = page.eval("[...document.images].map(i => [i.src, i.complete && i.naturalWidth > 0])")
        broken = [src for src, ok in images if not ok]
        assert len(images) >= 5 and not broken, f"{len(images)} images, broken: {broken}"
        videos = page.eval("[...document.querySelectorAll('video')].map(v => [v.currentSrc, v.readyState,"
                           " v.duration, v.error && v.error.code])")
        bad = [v for v in videos if v[1] < 1 or not v[2] or v[2] <= 0]
        assert len(videos) >= 4 and not bad, f"videos that did not load: {bad} of {videos}"
        return len(images), len(videos)


def main():
    cdp.skip_without_chromium()
    efsim = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="efsim-report-browser-") as tmp:
        n_img, n_vid = check_real_report(efsim, tmp)
        print(f"ok: the tiny experiment's report: {n_img} images, {n_vid} videos load")
        results = os.path.join(tmp, "results")
        os.makedirs(results)
        with open(os.path.join(results, "table1.csv"), "w") as f:
            f.write(TABLE)
        with open(os.path.join(results, "summary.json"), "w") as f:
            f.write('{"claims": []}\n')
        page_path = os.path.join(tmp, "report.html")
        r = subprocess.run([efsim, "report", "--results", results, "--out", page_path],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        with cdp.Browser(width=1400, height=1000) as b:
            page = b.new_page()
            page.goto("file://" + page_path)
            page.settle(0.5)
            assert not page.errors, page.errors
            images = page.eval("[...document.images].map(i => [i.src, i.complete && i.naturalWidth > 0])")
            assert images, "no images on the page"
            broken = [src for src, ok in images if not ok]
            assert not broken, f"images that did not load: {broken}"
            videos = page.eval("[...document.querySelectorAll('video')].map(v => [v.currentSrc, v.readyState])")
            bad_videos = [src for src, state in videos if state < 1]
            assert not bad_videos, f"videos that did not load: {bad_videos}"
            charts = page.eval("document.querySelectorAll('.charts svg').length")
            assert charts == 3, f"{charts} charts"
            # Side by side: the first two charts share a row.
            tops = page.eval("[...document.querySelectorAll('.charts svg')].map(s => s.getBoundingClientRect().top)")
            assert abs(tops[0] - tops[1]) < 1, f"charts stacked: {tops}"
            text = page.eval("document.body.innerText")
            assert "prior" in text, "the prior method row is missing"
            assert page.eval("document.querySelectorAll('td b').length") >= 3, "no best value in bold"
            shot = page.screenshot(os.path.join(tmp, "shot.png"))
            w, h, bpp, rows = png_pixels(shot)
            colours = set()
            dark = 0
            for row in rows[::7]:
                for i in range(0, len(row), bpp * 5):
                    px = row[i:i + 3]
                    colours.add(px)
                    dark += sum(px) < 600
            assert len(colours) > 20 and dark > 100, f"screenshot looks blank: {len(colours)} colours, {dark} dark"
            print(f"ok: {len(images)} images, {len(videos)} videos, {charts} charts, {page.requests} requests, "
                  f"{len(colours)} colours in the screenshot")
    return 0


if __name__ == "__main__":
    sys.exit(main())
