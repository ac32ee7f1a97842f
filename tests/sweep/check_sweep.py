#!/usr/bin/env python3
"""Checks of `skate sweep` output (standard library only).

check_sweep.py maps DIR        sweep.csv, summary.md and both maps exist; every map cell's colour
                               (read back from the PNG at the cell's centre, the layout of
                               docs/sweep.md) is the value the CSV gives for that cell.
check_sweep.py same A B        A/sweep.csv and B/sweep.csv hold the same rows (sorted, compared
                               byte for byte without the wall-clock columns) and A/summary.md
                               equals B/summary.md.
check_sweep.py k8s FILE N      FILE is a Kubernetes List: an Indexed Job of N completions whose
                               command reads JOB_COMPLETION_INDEX, and a merge Job.
check_sweep.py payload DIR     the payload_mass x payload_declared sweep: a declared payload is
                               in the controller's model (the host's model mass) and in the
                               simulated robot, an undeclared one only in the latter; with the
                               load known, the torso's height is tracked better.
check_sweep.py dims DIR        every job of the speed x yaw_rate x planner/swing_height x incline
                               sweep ran what its row says: its plan's forward speed and yaw rate
                               once skating, its hind swing's apex above the stance, its world's
                               slope (the truth's terrain normal), and the copies it ran from.
"""
import csv
import json
import math
import struct
import sys
import zlib

# The columns that measure the machine, not the run (docs/sweep.md): they differ between two runs
# of one sweep.
WALL_CLOCK_COLUMNS = (
    "wall_s",
    "wall_time",
    "real_time_factor",
    "loop_compute_p50_us",
    "loop_compute_p99_us",
    "loop_period_p99_us",
    "loop_overruns",
)
LOW, HIGH = (0xD7, 0x30, 0x27), (0x1A, 0x98, 0x50)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB/RGBA non-interlaced PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, chunk = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            if depth != 8 or colour not in (2, 6) or interlace != 0:
                fail(path + ": expected an 8-bit RGB(A) non-interlaced PNG")
        elif kind == b"IDAT":
            idat += chunk
    raw = zlib.decompress(idat)
    bpp = 3 if colour == 2 else 4
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[i], bytearray(raw[i + 1 : i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp : x * bpp + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def fmt(v):
    return "%.10g" % v


def check_maps(out):
    info = json.load(open(out + "/sweep.json"))
    rows = list(csv.DictReader(open(out + "/sweep.csv")))
    if len(rows) != info["jobs"] or not rows:
        fail("sweep.csv has %d rows, the sweep %d jobs" % (len(rows), info["jobs"]))
    summary = open(out + "/summary.md").read()
    if "## " + info["parameters"][0]["name"] not in summary:
        fail("summary.md has no section per parameter")
    mx, my = info["map"]
    xs = sorted({float(r[mx]) for r in rows})
    ys = sorted({float(r[my]) for r in rows})
    cells = {}
    for r in rows:
        c = cells.setdefault((xs.index(float(r[mx])), ys.index(float(r[my]))), [0, 0, []])
        c[0] += 1
        if r["pass"] == "1":
            c[1] += 1
            if r["cot"]:
                c[2].append(float(r["cot"]))
    rate = {k: c[1] / c[0] for k, c in cells.items()}
    cot = {k: sum(c[2]) / len(c[2]) for k, c in cells.items() if c[2]}
    lo, hi = (min(cot.values()), max(cot.values())) if cot else (0.0, 1.0)
    if hi - lo < 1e-9:
        lo, hi = lo - 0.05, hi + 0.05
    checked = 0
    # Success rate: 0 red, 1 green; COT: the lowest green, the highest red.
    for name, values, vlo, vhi in (("success_rate", rate, 0.0, 1.0), ("cot", cot, hi, lo)):
        path = "%s/maps/%s.png" % (out, name)
        w, h, pixels = read_png(path)
        for i in range(len(xs)):
            for j in range(len(ys)):
                px = int(w * (0.15 + 0.65 * (i + 0.5) / len(xs)))
                py = int(h * (1.0 - (0.15 + 0.75 * (j + 0.5) / len(ys))))
                got = pixels[py][px]
                if (i, j) not in values:
                    if got != (255, 255, 255):
                        fail("%s cell (%d, %d) has no value but colour %s" % (path, i, j, got))
                    continue
                t = (values[(i, j)] - vlo) / (vhi - vlo)
                want = tuple(LOW[k] + t * (HIGH[k] - LOW[k]) for k in range(3))
                if max(abs(got[k] - want[k]) for k in range(3)) > 3:
                    fail(
                        "%s cell %s=%s %s=%s: colour %s, the CSV's value %.4f gives %s"
                        % (path, mx, fmt(xs[i]), my, fmt(ys[j]), got, values[(i, j)],
                           tuple(round(v) for v in want))
                    )
                checked += 1
    print("maps: %d cells of 2 maps agree with sweep.csv (%d rows)" % (checked, len(rows)))


def rows_without_wall_clock(path):
    rows = list(csv.reader(open(path)))
    keep = [i for i, name in enumerate(rows[0]) if name not in WALL_CLOCK_COLUMNS]
    return [",".join(r[i] for i in keep) for r in rows[:1]] + sorted(
        ",".join(r[i] for i in keep) for r in rows[1:]
    )


def check_same(a, b):
    ra, rb = rows_without_wall_clock(a + "/sweep.csv"), rows_without_wall_clock(b + "/sweep.csv")
    if ra != rb:
        for x, y in zip(ra, rb):
            if x != y:
                fail("sweep.csv differs (wall-clock columns %s excepted):\n  %s\n  %s"
                     % (", ".join(WALL_CLOCK_COLUMNS), x, y))
        fail("sweep.csv: %d rows vs %d" % (len(ra), len(rb)))
    if open(a + "/summary.md").read() != open(b + "/summary.md").read():
        fail("summary.md differs between %s and %s" % (a, b))
    print("same: %d rows (without %s) and summary.md identical" % (len(ra) - 1,
                                                                     ", ".join(WALL_CLOCK_COLUMNS)))


def check_k8s(path, shards):
    manifest = json.load(open(path))
    if manifest.get("kind") != "List" or len(manifest.get("items", [])) != 2:
        fail("expected a List of two Jobs")
    array, merge = manifest["items"]
    for job in (array, merge):
        if job.get("kind") != "Job" or job.get("apiVersion") != "batch/v1":
            fail("expected batch/v1 Jobs")
    spec = array["spec"]
    if spec.get("completionMode") != "Indexed" or spec.get("completions") != shards:
        fail("the array Job: completionMode %s, completions %s" %
             (spec.get("completionMode"), spec.get("completions")))
    command = " ".join(spec["template"]["spec"]["containers"][0]["command"])
    if "${JOB_COMPLETION_INDEX}/%d" % shards not in command or "--shard" not in command:
        fail("the array Job's command does not read JOB_COMPLETION_INDEX as its shard: " + command)
    merge_command = " ".join(merge["spec"]["template"]["spec"]["containers"][0]["command"])
    if "sweep merge" not in merge_command:
        fail("the second Job does not merge: " + merge_command)
    for job in (array, merge):
        pod = job["spec"]["template"]["spec"]
        if not pod.get("volumes") or not pod["containers"][0].get("volumeMounts"):
            fail("a Job without the shared output volume")
    print("k8s: Indexed Job of %d completions reading JOB_COMPLETION_INDEX, and a merge Job" % shards)


def check_index(out, replays):
    """index.html lists every CSV row with its result, failing criteria and replay (when the
    sweep kept full logs: the link's page exists and carries that job's run), else says why."""
    import html
    import re
    rows = {int(r["job"]): r for r in csv.DictReader(open(out + "/sweep.csv"))}
    page = open(out + "/index.html").read()
    entries = re.findall(r'<tr class="(pass|fail)"><td>job (\d+) \(seed (\d+)\)</td><td>(.*?)</td>'
                         r'<td>(.*?)</td><td>(.*?)</td><td>(.*?)</td></tr>', page)
    if len(entries) != len(rows):
        fail("index.html lists %d jobs, sweep.csv %d" % (len(entries), len(rows)))
    failed = 0
    for cls, job, seed, _, result, replay, criteria in entries:
        row = rows[int(job)]
        passed = row["pass"] == "1"
        if (cls == "pass") != passed or ("FAIL" in result) == passed or seed != row["seed"]:
            fail("index.html: job %s shown %s (seed %s), the CSV says pass=%s seed %s"
                 % (job, cls, seed, row["pass"], row["seed"]))
        if html.unescape(criteria) != row["failed"]:
            fail("index.html: job %s's failing criteria %r, the CSV's %r"
                 % (job, html.unescape(criteria), row["failed"]))
        failed += 0 if passed else 1
        link = re.match(r'<a href="([^"]+)">replay</a>', replay)
        if replays:
            if not link:
                fail("index.html: job %s has no replay (%s)" % (job, html.unescape(replay)))
            target = out + "/" + html.unescape(link.group(1))
            data = open(target.replace("index.html", "data.js")).read()
            if '"scenario"' not in data or not target.endswith("job_%06d/view/index.html" % int(job)):
                fail("index.html: job %s's replay %s is not that job's" % (job, target))
        elif link or "no logs kept" not in replay:
            fail("index.html: job %s: expected no replay at log level summary, got %s"
                 % (job, replay))
    if failed == 0:
        fail("the sweep has no failed job: the index's failure marking is untested")
    print("index.html: %d jobs, %d failed with their criteria, replays %s"
          % (len(entries), failed, "linked" if replays else "absent, said why"))


def check_dims(out):
    rows = list(csv.DictReader(open(out + "/sweep.csv")))
    if len(rows) != 16:
        fail("%d rows, expected 16" % len(rows))
    seen = set()
    for row in rows:
        job = "%s/runs/job_%06d" % (out, int(row["job"]))
        speed, yaw = float(row["speed"]), float(row["yaw_rate"])
        swing, incline = float(row["planner/swing_height"]), float(row["incline"])
        seen.add((speed, yaw, swing, incline))
        robot = open(job + "/robot.xml").read()
        if '<param name="swing_height" value="%s"/>' % row["planner/swing_height"] not in robot:
            fail(job + "/robot.xml does not set the planner's swing_height " + row["planner/swing_height"])
        if 'angle_deg="%s"' % row["incline"] not in open(job + "/world.xml").read():
            fail(job + "/world.xml is not inclined by " + row["incline"])
        plan = list(csv.DictReader(open(job + "/plan.csv")))
        moving = [r for r in plan if float(r["time"]) > 1.05]
        for r in moving:
            if abs(float(r["v_forward"]) - speed) > 1e-9 or abs(float(r["yaw_rate"]) - yaw) > 1e-9:
                fail("%s: at t %s the plan answers forward %s, yaw rate %s; the row asks %s, %s"
                     % (job, r["time"], r["v_forward"], r["yaw_rate"], speed, yaw))
        # The hind swing's apex above its stance height: the planner's swing_height.
        stance_z = float(plan[0]["LH_p_BWi_C_z"])
        apex = max(float(r[leg + "_p_BWi_C_z"]) for r in moving for leg in ("LH", "RH")) - stance_z
        if abs(apex - swing) > 2e-3:
            fail("%s: swing apex %.4f m above the stance, the row asks %.4f" % (job, apex, swing))
        # The world's slope, from the truth's terrain normal (rising along +x: n = (-sin a, 0, cos a)).
        gt = list(csv.DictReader(open(job + "/ground_truth.csv")))
        n_x, n_z = float(gt[-1]["n_terrain_I_x"]), float(gt[-1]["n_terrain_I_z"])
        slope = math.degrees(math.atan2(-n_x, n_z))
        if abs(slope - incline) > 0.05:
            fail("%s: the ground slopes %.3f deg, the row asks %.3f" % (job, slope, incline))
        print("job %s: speed %.2f yaw %.2f swing %.3f (apex %.4f) incline %.1f (slope %.3f): %s"
              % (row["job"], speed, yaw, swing, apex, incline, slope,
                 "pass" if row["pass"] == "1" else "FAIL " + row["failed"]))
    if len(seen) != 16:
        fail("%d distinct combinations, expected 16" % len(seen))
    print("dims: every job ran what its row says")
    check_index(out, replays=True)


def check_payload(out):
    rows = list(csv.DictReader(open(out + "/sweep.csv")))
    if len(rows) != 8:
        fail("%d rows, expected 8" % len(rows))
    bare = [json.load(open("%s/runs/job_%06d/sim_summary.json" % (out, int(r["job"]))))["total_mass"]
            for r in rows if float(r["payload_mass"]) == 0.0]
    if len(bare) != 4 or max(bare) - min(bare) > 1e-9:
        fail("the unloaded jobs' simulated masses differ: %s" % bare)
    bare = bare[0]
    height_rms = {0: [], 1: []}
    for row in rows:
        job = "%s/runs/job_%06d" % (out, int(row["job"]))
        mass, declared = float(row["payload_mass"]), int(float(row["payload_declared"]))
        sim = json.load(open(job + "/sim_summary.json"))
        host = json.load(open(job + "/host_summary.json"))
        robot = open(job + "/robot.xml").read()
        has_element = '<payload mass="%s" xyz="%s 0 %s"/>' % (
            row["payload_mass"], row["payload_x"], row["payload_z"]) in robot
        if has_element != (declared == 1 and mass > 0):
            fail("%s/robot.xml: <payload> %s, the row asks mass %s declared %d"
                 % (job, "present" if has_element else "absent", mass, declared))
        expect = {
            "simulated mass": (sim["total_mass"], bare + mass),
            "unknown payload": (sim["payload_mass"], mass * (1 - declared)),
            "declared payload": (sim["declared_payload_mass"], mass * declared),
            "controller's model mass": (host["model_mass"], bare + mass * declared),
        }
        for what, (got, want) in expect.items():
            if abs(got - want) > 1e-9:
                fail("%s: %s %.6f kg, expected %.6f" % (job, what, got, want))
        if row["pass"] != "1":
            fail("%s failed: %s" % (job, row["failed"]))
        if mass > 0:
            height_rms[declared].append(float(row["height_tracking_rms"]))
        print("job %s: payload %.1f kg %s: model %.3f kg, simulated %.3f kg, height rms %.4f m"
              % (row["job"], mass, "declared" if declared else "unknown", host["model_mass"],
                 sim["total_mass"], float(row["height_tracking_rms"])))
    known, unknown = (sum(height_rms[d]) / len(height_rms[d]) for d in (1, 0))
    print("loaded: height tracking rms %.4f m known, %.4f m unknown (ratio %.2f)"
          % (known, unknown, known / unknown))
    if not known < unknown:
        fail("the controller that knows the payload tracks its height no better (%.4f >= %.4f m)"
             % (known, unknown))
    print("payload: the declared payload is the controller's, the unknown one only the simulator's")


if __name__ == "__main__":
    if sys.argv[1] == "maps":
        check_maps(sys.argv[2])
    elif sys.argv[1] == "same":
        check_same(sys.argv[2], sys.argv[3])
    elif sys.argv[1] == "k8s":
        check_k8s(sys.argv[2], int(sys.argv[3]))
    elif sys.argv[1] == "payload":
        check_payload(sys.argv[2])
    elif sys.argv[1] == "dims":
        check_dims(sys.argv[2])
    else:
        fail("unknown check " + sys.argv[1])
