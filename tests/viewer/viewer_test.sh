#!/usr/bin/env bash
# viewer_test.sh — the plan viewer in a real headless browser (Debian's chromium). Plans PROBLEM_DIR,
# writes the viewer with `asymov view`, then loads the page in chromium at chosen plan times and
# checks: no console error and no script error; the poses the page shows (its #poses element, what it
# draws) are the plan's poses at that time (`asymov view --at T`, the validator's world timeline);
# the slider (driven by an input event) and play (animation under virtual time) move the robots;
# the page's title names the problem file, not its path. A screenshot is kept in ARTIFACT_DIR.
# Usage: viewer_test.sh ASYMOV_BIN PROBLEM_DIR ARTIFACT_DIR [CHROMIUM]
set -uo pipefail
asymov="$1"; problem="$2"; artifacts="$3"; chromium="${4:-chromium}"
name="$(basename "$problem")"
work="$(mktemp -d "${TMPDIR:-/tmp}/asymov-viewer-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v "$chromium" >/dev/null || fail "chromium not found ('$chromium'): deploy/install-deps.sh installs it"
mkdir -p "$artifacts"

"$asymov" plan "$problem/scene.yaml" "$problem/domain.pddl" "$problem/problem.pddl" --seed 3 --quiet \
  -o "$work/plan.json" >"$work/plan.log" 2>&1 || { cat "$work/plan.log"; fail "asymov plan failed"; }
"$asymov" view "$work/plan.json" -o "$work/plan.html" --quiet || fail "asymov view failed"
makespan="$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(max(a["end"] for a in d["actions"]))' "$work/plan.json")"

# browse FRAGMENT OUT: the page's DOM after load (and 3 s of virtual time), and chromium's log.
browse() {
  timeout 90 "$chromium" --headless=new --no-sandbox --disable-gpu --no-first-run --disable-extensions \
    --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --virtual-time-budget=3000 \
    --dump-dom "file://$work/plan.html#$1" >"$2.html" 2>"$2.log" || { cat "$2.log"; fail "chromium failed on #$1"; }
  if grep -E "CONSOLE|Uncaught" "$2.log" | grep -qiE "error|uncaught"; then
    grep -E "CONSOLE|Uncaught" "$2.log"; fail "console error on #$1"
  fi
}
# check_poses OUT T TOLERANCE: the page's poses at T are the plan's.
check_poses() {
  "$asymov" view "$work/plan.json" --at "$2" >"$1.expected.json" || fail "asymov view --at $2 failed"
  python3 - "$1.html" "$1.expected.json" "$2" "$3" <<'PY' || exit 1
import html, json, math, re, sys
dom, expected_file, t, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
page = open(dom).read()
errors = re.search(r'<pre id="errors"[^>]*>(.*?)</pre>', page, re.S)
if errors is None or errors.group(1).strip():
    sys.exit(f"FAIL: script errors on the page: {errors.group(1) if errors else 'no #errors element'}")
poses = re.search(r'<pre id="poses"[^>]*>(.*?)</pre>', page, re.S)
if poses is None:
    sys.exit("FAIL: no #poses element")
shown = json.loads(html.unescape(poses.group(1)))
want = json.loads(open(expected_file).read())
if abs(shown["t"] - t) > 1e-6:
    sys.exit(f"FAIL: the page shows t={shown['t']}, not {t}")
body = re.search(r'<body[^>]*data-time="([^"]+)"', page)
slider = re.search(r'<input id="slider"[^>]*value="([^"]+)"', page)
if body is None or abs(float(body.group(1)) - t) > 1e-6 or slider is None or abs(float(slider.group(1)) - t) > 1e-6:
    sys.exit(f"FAIL: body data-time / slider value are {body and body.group(1)} / {slider and slider.group(1)}, not {t}")
if set(shown["bodies"]) != set(want["bodies"]):
    sys.exit(f"FAIL: bodies {sorted(shown['bodies'])} vs {sorted(want['bodies'])}")
worst = 0.0
for name, (x, y, yaw) in want["bodies"].items():
    sx, sy, syaw = shown["bodies"][name]
    dyaw = abs(math.atan2(math.sin(syaw - yaw), math.cos(syaw - yaw)))
    err = max(math.hypot(sx - x, sy - y), dyaw)
    worst = max(worst, err)
    if err > tol:
        sys.exit(f"FAIL: t={t}: {name} shown at {sx:.4f},{sy:.4f},{syaw:.4f}, plan has {x:.4f},{y:.4f},{yaw:.4f}")
print(f"t={t:8.3f}: {len(want['bodies'])} bodies where the plan has them (worst {worst:.2e})")
PY
}

# 1. Chosen times: the start, inside motions, the end.
for t in 0 3.3 7.77 12.5 "$makespan"; do
  browse "t=$t" "$work/at"
  check_poses "$work/at" "$t" 0.002
done
# 2. The slider, as dragged: an input event on it moves everything there.
browse "slider=9.25" "$work/slider"
check_poses "$work/slider" 9.25 0.002
# 3. Play: under 3 s of virtual time at 5x the plan advances (and the poses still match the plan).
browse "play=1&speed=5" "$work/play"
t_played="$(python3 -c 'import html,json,re,sys; p=open(sys.argv[1]).read(); print(json.loads(html.unescape(re.search(r"<pre id=\"poses\"[^>]*>(.*?)</pre>", p, re.S).group(1)))["t"])' "$work/play.html")"
python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) > 1.0 else 1)' "$t_played" ||
  fail "play did not advance the plan (t = $t_played after 3 s of virtual time at 5x)"
check_poses "$work/play" "$t_played" 0.002
echo "play: t = $t_played after 3 s of virtual time at 5x"
# 4. The title names the problem file, not its path.
grep -q "<title>asymov plan — problem.pddl</title>" "$work/at.html" || fail "title: $(grep -o '<title>.*</title>' "$work/at.html")"
# 5. A screenshot, kept.
timeout 90 "$chromium" --headless=new --no-sandbox --disable-gpu --no-first-run --hide-scrollbars \
  --user-data-dir="$work/profile" --window-size=1280,1400 --virtual-time-budget=3000 \
  --screenshot="$artifacts/viewer-$name.png" "file://$work/plan.html#t=10" >/dev/null 2>&1 ||
  fail "chromium could not take the screenshot"
size=$(stat -c %s "$artifacts/viewer-$name.png" 2>/dev/null || echo 0)
[[ $size -gt 20000 ]] || fail "screenshot $artifacts/viewer-$name.png is $size bytes"
cp "$work/plan.html" "$artifacts/viewer-$name.html"
echo "PASS: the viewer of $name shows the plan's poses in chromium; screenshot $artifacts/viewer-$name.png"
