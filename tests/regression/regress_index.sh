#!/usr/bin/env bash
# skate regress's index.html marks a failed run: the shipped configs copied, wheels_straight
# run as it is and as a copy whose min_mean_speed (5 m/s) it cannot meet, one trial each. The
# index lists both runs, the failed one marked FAIL with runs.csv's failing criteria, each with
# a replay link whose page exists and whose data names its scenario and result.
#   regress_index.sh SKATE SOURCE_DIR OUT
set -euo pipefail
skate=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
cp -r "$src/configs" "$out/configs"
sed -e 's/name="wheels_straight"/name="wheels_straight_fail"/' \
    -e 's/name="min_mean_speed" value="0.30"/name="min_mean_speed" value="5"/' \
    "$out/configs/scenarios/wheels_straight.xml" >"$out/configs/scenarios/wheels_straight_fail.xml"
grep -q 'name="min_mean_speed" value="5"' "$out/configs/scenarios/wheels_straight_fail.xml"
timeout 300 "$skate" regress --configs "$out/configs" --only wheels_straight wheels_straight_fail \
  --trials 1 -j 2 --report "$out/report" >"$out/regress.out" 2>&1 || true
python3 - "$out/report" <<'PY'
import csv, html, json, os, re, sys
report = sys.argv[1]
runs = {(r["scenario"], r["trial"]): r for r in csv.DictReader(open(report + "/runs.csv"))}
page = open(report + "/index.html").read()
rows = re.findall(r'<tr class="(pass|fail)"><td>(\S+) trial (\d+) \(seed \d+\)</td><td>.*?</td>'
                  r'<td>(.*?)</td><td>(.*?)</td><td>(.*?)</td></tr>', page)
assert len(rows) == 2 == len(runs), "index rows %d, runs %d" % (len(rows), len(runs))
for cls, scenario, trial, result, replay, criteria in rows:
    run = runs[(scenario, trial)]
    passed = run["pass"] == "1"
    assert (cls == "pass") == passed and ("FAIL" in result) != passed, (scenario, cls, run["pass"])
    assert html.unescape(criteria) == run["failed"], (criteria, run["failed"])
    link = re.match(r'<a href="([^"]+)">replay</a>', replay)
    assert link, "%s: no replay (%s)" % (scenario, replay)
    data = open(os.path.join(report, html.unescape(link.group(1))).replace("index.html", "data.js")).read()
    fields = json.loads(data[data.index("=") + 1:data.rindex(";")])
    assert fields["scenario"] == scenario and fields["pass"] == passed, (scenario, fields["pass"])
    print("%s trial %s: %s%s, replay %s" % (scenario, trial, "pass" if passed else "FAIL: ",
                                             run["failed"], link.group(1)))
fail = runs[("wheels_straight_fail", "1")]
assert fail["pass"] == "0" and "min_mean_speed" in fail["failed"], fail
assert runs[("wheels_straight", "1")]["pass"] == "1", "wheels_straight itself failed"
print("regress_index: the failed run is marked with its criteria; both replays linked")
PY
