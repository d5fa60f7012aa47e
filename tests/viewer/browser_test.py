#!/usr/bin/env python3
"""`polymtsp view` pages in a real browser (issue 17): headless Chromium opens the page from a
file URL; the DOM it dumps (after the page's script ran) and a screenshot are checked against
plan.json.

usage: browser_test.py POLYMTSP_CLI SOURCE_DIR

Checks, for a polygon map (data/warehouse.txt, 3 robots) and a ROS map_server grid made here:
  - one route element per robot, its points the plan's path (map -> page transform checked
    against the depot), legend lengths equal to plan.json's (exact doubles) and shown to 2 decimals;
  - one goal element per visited city, numbered 1..n in visit order with the input index;
  - #t=end puts each robot marker at its route's end, at the time its slowest robot needs;
    #t=T/2 puts each marker at the point half of the time along its path (computed here);
  - the screenshot shows each robot's colour;
  - the grid map's page embeds the grid as a PNG of the grid's size;
  - a plan with a time per tour (fleet plans) shows the times and moves robot i at length_i / time_i;
  - a SOM run's frames.json (solve --frames DIR, view --frames DIR): the epoch slider's max is the
    number of epochs; #epoch=last shows that epoch, one ring element per robot with as many points
    as its ring has nodes in frames.json, placed by the page's map -> page transform.
Exit 77 (CTest SKIP_RETURN_CODE) with a message when chromium is not installed.
"""

import base64
import html.parser
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

CLI, SOURCE = sys.argv[1], sys.argv[2]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
BROWSER_TIMEOUT = 60  # seconds per browser run (about 5 s each on a loaded 2-core VM)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def browser(url, *flags):
    profile = tempfile.mkdtemp(prefix="polymtsp-chromium-")
    try:
        r = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--hide-scrollbars",
             f"--user-data-dir={profile}", "--allow-file-access-from-files", *flags, url],
            capture_output=True, text=True, timeout=BROWSER_TIMEOUT)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if r.returncode != 0:
        fail(f"chromium {flags}: exit {r.returncode}: {r.stderr[-500:]}")
    return r.stdout


class Dom(html.parser.HTMLParser):
    """The elements the checks need, with their attributes, from the dumped DOM."""

    def __init__(self, text):
        super().__init__()
        self.routes, self.markers, self.goals, self.legend, self.images, self.depot = [], [], [], [], [], None
        self.rings, self.epoch_label = [], None
        self.selfcheck, self._in, self._open_goal = None, None, False
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        cls = a.get("class", "")
        if tag == "polyline" and cls == "route":
            self.routes.append(a)
        elif tag in ("polyline", "polygon") and cls == "ring":
            self.rings.append(dict(a, tag=tag))
        elif tag == "div" and a.get("id") == "epoch-label":
            self._in = "epoch-label"
            self.epoch_label = ""
        elif tag == "circle" and cls == "marker":
            self.markers.append(a)
        elif tag == "g" and cls == "goal":
            self.goals.append(dict(a, title=""))
            self._open_goal = True
        elif tag == "title" and self.goals and self._in is None and self._open_goal:
            self._in = "goal-title"
        elif tag == "rect" and cls == "depot":
            self.depot = a
        elif tag == "image":
            self.images.append(a)
        elif tag == "span" and cls == "legend-length":
            self.legend.append(dict(a, text=""))
            self._in = "legend"
        elif tag == "pre" and a.get("id") == "polymtsp-selfcheck":
            self._in = "selfcheck"
            self.selfcheck = ""

    def handle_endtag(self, tag):
        if tag in ("span", "pre", "title", "div"):
            self._in = None
        if tag == "g":
            self._open_goal = False

    def handle_data(self, data):
        if self._in == "legend":
            self.legend[-1]["text"] += data
        elif self._in == "goal-title":
            self.goals[-1]["title"] += data
        elif self._in == "selfcheck":
            self.selfcheck += data
        elif self._in == "epoch-label":
            self.epoch_label += data


def points(attr):
    return [tuple(float(v) for v in p.split(",")) for p in attr.split()]


def near(a, b, tol=0.01):  # page coordinates are rounded to 0.001 px
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tol


def along(path, frac):
    """The point at fraction frac of the path's length (map units)."""
    seg = [math.dist(path[k - 1], path[k]) for k in range(1, len(path))]
    d, total = 0.0, sum(seg)
    goal = frac * total
    for k, s in enumerate(seg):
        if d + s >= goal and s > 0:
            f = (goal - d) / s
            return (path[k][0] + f * (path[k + 1][0] - path[k][0]), path[k][1] + f * (path[k + 1][1] - path[k][1]))
        d += s
    return tuple(path[-1])


def page_transform(dom, plan):
    """The page's map -> page transform, from the depot square (14 px wide) and the first route."""
    dx, dy = float(dom.depot["x"]) + 7, float(dom.depot["y"]) + 7
    p0 = plan["tours"][0]["path"]
    q0 = points(dom.routes[0]["points"])
    j = max(range(len(p0)), key=lambda n: math.dist(p0[0], p0[n]))
    s = math.dist(q0[0], q0[j]) / math.dist(p0[0], p0[j])
    return lambda p: (dx + (p[0] - plan["depot"][0]) * s, dy - (p[1] - plan["depot"][1]) * s)


def check_frames(page, plan, frames, tag):
    """#epoch=last: the last epoch's rings, one element per robot, nodes where frames.json puts them."""
    epochs = frames["epochs"]
    dom = Dom(browser("file://" + os.path.abspath(page) + "#epoch=last", "--dump-dom"))
    sc = json.loads(dom.selfcheck)
    k, last = len(plan["tours"]), epochs[-1]
    if sc.get("epochs") != len(epochs) or sc["epoch_slider"]["max"] != len(epochs) or sc["epoch_slider"]["value"] != len(epochs):
        fail(f"{tag}: epoch slider {sc.get('epoch_slider')} ({sc.get('epochs')} epochs), frames.json has {len(epochs)}")
    if sc["epoch"] != last["epoch"] or not (dom.epoch_label or "").startswith(f"epoch {last['epoch']} "):
        fail(f"{tag}: #epoch=last shows epoch {sc['epoch']} ('{dom.epoch_label}'), the last is {last['epoch']}")
    if f"G = {last['gain']:.4g}"[:7] not in dom.epoch_label:
        fail(f"{tag}: epoch label '{dom.epoch_label}' does not show G = {last['gain']}")
    if len(dom.rings) != k or len(last["rings"]) != k:
        fail(f"{tag}: {len(dom.rings)} ring elements, {len(last['rings'])} rings in frames.json, {k} robots")
    to_page = page_transform(dom, plan)
    for i, (e, ring) in enumerate(zip(dom.rings, last["rings"])):
        if e["tag"] != "polygon":  # the warehouse robots have closed tours: their rings are cycles
            fail(f"{tag}: ring {i} of a closed tour is drawn as a {e['tag']}, not a closed polygon")
        pp = points(e["points"])
        if len(pp) != len(ring) or sc["ring_nodes"][i] != len(ring):
            fail(f"{tag}: ring {i} has {len(pp)} points on the page, {len(ring)} nodes in frames.json")
        for q, node in zip(pp, ring):
            if not near(q, to_page(node), 0.05):
                fail(f"{tag}: ring {i} node {node} drawn at {q}, expected {to_page(node)}")


def check_page(page, plan, tag, half_check=True, shot=None):
    url = "file://" + os.path.abspath(page)
    # One browser run dumps the DOM and, when asked, takes the screenshot too.
    extra = [f"--screenshot={shot}", "--window-size=1200,1000"] if shot else []
    dom = Dom(browser(url + "#t=end", "--dump-dom", *extra))
    k = len(plan["tours"])
    if dom.selfcheck is None:
        fail(f"{tag}: the page wrote no self-check (its script did not run?)")
    sc = json.loads(dom.selfcheck)
    if len(dom.routes) != k or sc["routes"] != k:
        fail(f"{tag}: {len(dom.routes)} route elements (self-check {sc['routes']}) for {k} robots")
    lengths = [t["length"] for t in plan["tours"]]
    if [float(e["data-length"]) for e in dom.legend] != lengths or sc["legend_lengths"] != lengths:
        fail(f"{tag}: legend lengths {[e['data-length'] for e in dom.legend]} != plan.json {lengths}")
    for e, t in zip(dom.legend, plan["tours"]):
        if f": {t['length']:.2f} " not in e["text"]:
            fail(f"{tag}: legend text '{e['text']}' does not show {t['length']:.2f}")
        if "time" in t and (float(e.get("data-time", "nan")) != t["time"] or f", {t['time']:.2f} s" not in e["text"]):
            fail(f"{tag}: legend '{e['text']}' (data-time {e.get('data-time')}) does not show the tour time {t['time']}")
    # The page's transform, from the depot square (14 px wide) and one route's points.
    dx, dy = float(dom.depot["x"]) + 7, float(dom.depot["y"]) + 7
    for i, (route, tour) in enumerate(zip(dom.routes, plan["tours"])):
        pp = points(route["points"])
        if len(pp) != len(tour["path"]):
            fail(f"{tag}: route {i} has {len(pp)} points, its path {len(tour['path'])}")
        if not near(pp[0], (dx, dy), 0.002):
            fail(f"{tag}: route {i} starts at {pp[0]}, not at the depot {dx, dy}")
        goals = [g for g in dom.goals if g["data-robot"] == str(i)]
        if [int(g["data-order"]) for g in goals] != list(range(1, len(tour["cities"]) + 1)):
            fail(f"{tag}: robot {i}: goal numbers {[g['data-order'] for g in goals]}")
        if [int(g["data-input"]) for g in goals] != tour["cities"]:
            fail(f"{tag}: robot {i}: goal input indices differ from plan.json's cities")
        for g in goals:  # the hover text
            want = f"robot {tour.get('robot', i + 1)}, goal {g['data-order']} of {len(goals)}, input city {g['data-input']}"
            if g["title"] != want:
                fail(f"{tag}: goal hover text '{g['title']}', expected '{want}'")
    to_page = page_transform(dom, plan)
    # #t=end: every marker at its route's end; the clock at the slowest robot's time.
    speeds = [t["length"] / t["time"] if t.get("time") else 1.0 for t in plan["tours"]]
    t_end = max(L / v for L, v in zip(lengths, speeds))
    if not math.isclose(sc["t"], t_end, rel_tol=1e-12) or not math.isclose(sc["t_end"], t_end, rel_tol=1e-12):
        fail(f"{tag}: #t=end shows t = {sc['t']} (end {sc['t_end']}), expected {t_end}")
    for i, (m, route) in enumerate(zip(dom.markers, dom.routes)):
        if not near((float(m["cx"]), float(m["cy"])), points(route["points"])[-1]):
            fail(f"{tag}: #t=end: marker {i} at {m['cx']},{m['cy']}, its route ends at {points(route['points'])[-1]}")
    if not half_check:
        return dom
    # #t=T/2: robot i has gone min(1, T/2 * v_i / L_i) of its path.
    half = t_end / 2
    dom2 = Dom(browser(url + f"#t={half!r}", "--dump-dom"))
    for i, (m, tour) in enumerate(zip(dom2.markers, plan["tours"])):
        want = to_page(along(tour["path"], min(1.0, half * speeds[i] / lengths[i])))
        if not near((float(m["cx"]), float(m["cy"])), want, 0.05):
            fail(f"{tag}: #t={half}: marker {i} at {m['cx']},{m['cy']}, expected {want}")
    return dom


# ---- screenshot colours (PNG decoded by hand: zlib + the five scanline filters) ----

def png_pixels(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("screenshot is not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        fail(f"screenshot PNG type {depth}/{ctype}/{interlace} not handled")
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), w * bpp
    prev, rows, pos = bytearray(stride), [], 0
    for _ in range(h):
        f, line = raw[pos], bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def check_colours(shot, colours, tag):
    w, h, bpp, rows = png_pixels(open(shot, "rb").read())
    counts = {c: 0 for c in colours}
    want = {c: tuple(int(c[i:i + 2], 16) for i in (1, 3, 5)) for c in colours}
    for row in rows:
        for x in range(0, w * bpp, bpp):
            px = row[x:x + 3]
            for c, rgb in want.items():
                if abs(px[0] - rgb[0]) <= 2 and abs(px[1] - rgb[1]) <= 2 and abs(px[2] - rgb[2]) <= 2:
                    counts[c] += 1
    for c, n in counts.items():
        if n < 50:
            fail(f"{tag}: screenshot {w}x{h} has {n} pixels of robot colour {c}")


def colours_of(page):
    text = open(page).read()
    data = json.loads(text.split('id="plan-data">', 1)[1].split("</script>", 1)[0])
    return [r["colour"] for r in data["robots"]]


def main():
    if not CHROMIUM:
        print("SKIPPED: chromium not found (install it: scripts/setup.sh)")
        sys.exit(77)
    tmp = tempfile.mkdtemp(prefix="polymtsp-viewer-")
    try:
        # A polygon map with three robots.
        wh = os.path.join(SOURCE, "data", "warehouse.txt")
        plan_path, page = os.path.join(tmp, "plan.json"), os.path.join(tmp, "plan.html")
        fdir = os.path.join(tmp, "frames")
        run(CLI, "solve", wh, "--robots", "3", "--solver", "som-cc", "--seed", "1", "--quiet", "--out", plan_path, "--frames", fdir,
            "--width", "200")
        run(CLI, "view", plan_path, "--map", wh, "--out", page)
        plan = json.load(open(plan_path))
        shot = os.path.join(tmp, "shot.png")
        check_page(page, plan, "warehouse", shot=shot)
        colours = colours_of(page)
        if len(set(colours)) != 3:
            fail(f"robot colours not distinct: {colours}")
        check_colours(shot, colours, "warehouse")
        if os.environ.get("POLYMTSP_VIEWER_SHOT"):
            shutil.copy(shot, os.environ["POLYMTSP_VIEWER_SHOT"])
        # The SOM run's epochs (paper Fig. 5), from the folder solve --frames wrote.
        frames = json.load(open(os.path.join(fdir, "frames.json")))
        npng = len([f for f in os.listdir(fdir) if f.startswith("epoch_") and f.endswith(".png")])
        if npng != len(frames["epochs"]) or npng < 2:
            fail(f"frames: {npng} epoch pictures, {len(frames['epochs'])} epochs in frames.json")
        epage = os.path.join(tmp, "epochs.html")
        run(CLI, "view", plan_path, "--map", wh, "--frames", fdir, "--out", epage)
        check_frames(epage, plan, frames, "frames")
        # A fleet plan (fields of issue 14: a time per tour, so robots move at different speeds),
        # shown without its map.
        for i, t in enumerate(plan["tours"]):
            t["time"] = t["length"] / (0.5 + i)
        plan["max_time"] = max(t["time"] for t in plan["tours"])
        fplan, fpage = os.path.join(tmp, "fleet.json"), os.path.join(tmp, "fleet.html")
        json.dump(plan, open(fplan, "w"))
        run(CLI, "view", fplan, "--out", fpage)
        check_page(fpage, plan, "fleet")
        # A ROS map_server grid: a 60 x 40 room (0.1 m pixels, origin (-1, -2)) with a pillar.
        w, h = 60, 40
        pix = [[0 if x in (0, w - 1) or y in (0, h - 1) or (25 <= x < 35 and 15 <= y < 25) else 254 for x in range(w)]
               for y in range(h)]
        with open(os.path.join(tmp, "room.pgm"), "w") as f:
            f.write(f"P2\n{w} {h}\n255\n" + "\n".join(" ".join(map(str, r)) for r in pix) + "\n")
        yaml = os.path.join(tmp, "room.yaml")
        with open(yaml, "w") as f:
            f.write("image: room.pgm\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
        cities = os.path.join(tmp, "cities.txt")
        with open(cities, "w") as f:
            f.write("0.0 -1.0\n4.0 -1.0\n4.0 1.5\n0.0 1.5\n2.0 -1.2\n2.0 1.6\n")
        gplan, gpage = os.path.join(tmp, "grid_plan.json"), os.path.join(tmp, "grid.html")
        run(CLI, "solve", yaml, "--cities", cities, "--robots", "2", "--quiet", "--out", gplan)
        run(CLI, "view", gplan, "--map", yaml, "--out", gpage)
        dom = check_page(gpage, json.load(open(gplan)), "grid", half_check=False)
        img = [i for i in dom.images if i.get("id") == "grid-image"]
        if len(img) != 1 or not img[0]["href"].startswith("data:image/png;base64,"):
            fail("grid: the page has no embedded grid image")
        gw, gh = struct.unpack(">II", base64.b64decode(img[0]["href"].split(",", 1)[1])[16:24])
        if (gw, gh) != (w, h) or (img[0]["width"], img[0]["height"]) != (str(w), str(h)):
            fail(f"grid: embedded image {gw}x{gh} (drawn {img[0]['width']}x{img[0]['height']}), the grid is {w}x{h}")
        if "http://" in open(gpage).read().replace("http://www.w3.org/2000/svg", ""):
            fail("the page refers to the network")
        print("viewer browser checks passed")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


main()
