#!/usr/bin/env python3
"""Checks a `gnp replay` page in headless Chromium against its trace.

  replay_browser.py SOURCE_DIR PAGE.html TRACE.json STEP STEP...

For each step: moves the timeline there (as a user does: the range input's value and its input
event), then checks that the robot drawn on the field has the trace's position and heading
within a pixel (its centre and the middle of its front face, mapped through the page's own
field rectangle), and that the highlighted graph node is the last node the trace says the step
executed. At the end, checks that the page made no network request (DevTools network log, the
page's resource timing entries and Content-Security-Policy violations).
"""

import json
import math
import sys

sys.path.insert(0, sys.argv[1] + "/tools")
from replay_browser import Browser  # noqa: E402


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    _, _, page, trace_file, *steps = sys.argv
    trace = json.load(open(trace_file))
    records = [r for r in trace["records"] if r["episode"] == trace["records"][0]["episode"]]
    size = trace["world"]["robot_size_m"]
    width, height = trace["world"]["field_width_m"], trace["world"]["field_height_m"]
    b = Browser()
    try:
        url = b.open(page)
        for text in steps:
            k = int(text)
            b.driver.execute_script(
                "const t = document.getElementById('timeline');"
                "t.value = arguments[0];"
                "t.dispatchEvent(new Event('input', {bubbles: true}));", k)
            b.wait_for("document.body.dataset.step == %d" % k)
            drawn = b.driver.execute_script(
                "const f = document.getElementById('field-bounds').getBoundingClientRect();"
                "const m = document.getElementById('robot').getScreenCTM();"
                "const c = new DOMPoint(0, 0).matrixTransform(m);"
                "const h = new DOMPoint(arguments[0] / 2, 0).matrixTransform(m);"
                "const a = [...document.querySelectorAll('#graph .gnode.active')];"
                "return {left: f.left, top: f.top, width: f.width, height: f.height,"
                " cx: c.x, cy: c.y, fx: h.x, fy: h.y, active: a.map(e => +e.dataset.node),"
                " step: +document.getElementById('timeline').value};", size)
            r = records[k]
            if r["step"] != k or drawn["step"] != k:
                fail("step %d: the timeline shows %d, the record is step %d" % (k, drawn["step"], r["step"]))
            sx, sy = drawn["width"] / width, drawn["height"] / height

            def screen(x, y):
                return drawn["left"] + x * sx, drawn["top"] + (height - y) * sy

            x, y, heading = r["robot"]["x_m"], r["robot"]["y_m"], math.radians(r["robot"]["heading_deg"])
            want_c = screen(x, y)
            want_f = screen(x + 0.5 * size * math.cos(heading), y + 0.5 * size * math.sin(heading))
            for name, want, got in (("centre", want_c, (drawn["cx"], drawn["cy"])),
                                    ("front", want_f, (drawn["fx"], drawn["fy"]))):
                off = math.hypot(want[0] - got[0], want[1] - got[1])
                if off > 1.0:
                    fail("step %d: robot %s drawn at (%.2f, %.2f), the trace puts it at (%.2f, %.2f): "
                         "%.2f px off" % (k, name, got[0], got[1], want[0], want[1], off))
            # The front is half a robot from the centre: the check of the heading is not vacuous.
            if math.hypot(want_f[0] - want_c[0], want_f[1] - want_c[1]) < 5:
                fail("the robot is drawn too small to check its heading")
            nodes = r.get("nodes", [])
            if not nodes:
                fail("step %d: the trace records no node" % k)
            if drawn["active"] != [nodes[-1]]:
                fail("step %d: highlighted %s, the trace's node is %d" % (k, drawn["active"], nodes[-1]))
            print("step %d: robot within a pixel (centre %.2f, front %.2f px), node %d highlighted"
                  % (k, math.hypot(want_c[0] - drawn["cx"], want_c[1] - drawn["cy"]),
                     math.hypot(want_f[0] - drawn["fx"], want_f[1] - drawn["fy"]), nodes[-1]))
        # The page may play too: a second after play, it has moved on.
        b.driver.find_element("id", "btn-play").click()
        b.wait_for("window.gnpReplay.playingAt !== null && window.gnpReplay.step() != %s" % steps[-1])
        requests = [u for u in b.requests() if u.split("#")[0] != url.split("#")[0]]
        if requests:
            fail("the page made network requests: %s" % requests)
        entries = b.driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name);")
        if entries:
            fail("the page loaded resources: %s" % entries)
        blocked = b.driver.execute_script("return window.__gnpBlocked;")
        if blocked:
            fail("the page tried to load: %s" % blocked)
        print("no network request, no resource loaded, nothing blocked")
    finally:
        b.close()


if __name__ == "__main__":
    main()
