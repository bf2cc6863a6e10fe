#!/usr/bin/env bash
# deploy/compare-fd.sh — asymov-task against Fast Downward on a list of PDDL problems (issue #19).
# Builds Fast Downward from its public repository in a scratch folder (never part of asymov's
# build), then runs, one after the other and each under the same wall-clock limit and address-space
# limit, `fast-downward.py --alias lama-first` and `asymov-task plan --search lama` on every
# (domain, problem); checks both plans with `asymov-task validate`; prints a table (time, peak
# memory, plan length, solved, time and memory ratios asymov/FD) and a summary.
#
# Usage: deploy/compare-fd.sh [--fd-dir DIR] [--fd-repo URL_OR_PATH] [--asymov BIN]
#                             [--time-limit S] [--memory-limit MB] [--timer gnu|python]
#                             [--list FILE | --suite DIR | --ipc DIR] [--out DIR] [--build-only]
#   --fd-dir DIR      Fast Downward checkout + build (default ${XDG_CACHE_HOME:-$HOME/.cache}/asymov/fast-downward);
#                     cloned (git clone --depth 1) and built (./build.py release, under nice) unless
#                     DIR/builds/release/bin/downward already exists
#   --fd-repo URL     what to clone (default https://github.com/aibasel/downward.git; a local
#                     repository path, bare or not, works too)
#   --asymov BIN      asymov-task to measure (default build/bin/asymov-task, else asymov-task on PATH)
#   --time-limit S    wall-clock limit per planner run (default 300)
#   --memory-limit MB address-space limit (ulimit -v) per planner run (default 8192; 0 = none)
#   --list FILE       lines "domain problem" (paths relative to FILE's folder; # comments)
#   --suite DIR       DIR/problems.txt, as written by deploy/ipc-gen.py --suite DIR
#   --ipc DIR         every problem of an IPC tree: DIR/*/X.pddl with DIR/*/domain.pddl or
#                     DIR/*/X-domain.pddl (default, when no list is given: problems/ipc)
#   --out DIR         plans, logs, results.tsv/.csv/.md (default: a new folder under ${TMPDIR:-/tmp})
#   --timer           gnu: /usr/bin/time -f '%e %M' (default when installed); python: a python3
#                     wrapper (time.monotonic, wait4's ru_maxrss; Linux)
#   --build-only      clone and build Fast Downward, then stop
# Peak memory is the largest peak RSS of any single process of the run's tree (what wait4 reports):
# Fast Downward runs its translator and its search one after the other as children of the driver,
# so the larger of the two is its peak (the driver's own ~15 MB run beside them is not added).
# Installs nothing: it names the missing tools (git, cmake, make, g++, python3, timeout) and stops.
# Exit status: 0 when the comparison ran, 1 on a failure to build or run, 2 on bad arguments.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fd_dir="${XDG_CACHE_HOME:-$HOME/.cache}/asymov/fast-downward"
fd_repo=https://github.com/aibasel/downward.git
asymov="" time_limit=300 memory_limit=8192 list="" suite="" ipc="" out="" timer="" build_only=0

usage() { sed -n '2,31p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "compare-fd.sh: $*" >&2; exit 1; }
bad() { echo "compare-fd.sh: $*" >&2; exit 2; }
need() { [[ $# -ge 2 && -n "$2" ]] || bad "$1 needs a value"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --fd-dir) need "$@"; fd_dir="$2"; shift 2 ;;
    --fd-repo) need "$@"; fd_repo="$2"; shift 2 ;;
    --asymov) need "$@"; asymov="$2"; shift 2 ;;
    --time-limit) need "$@"; [[ "$2" =~ ^[0-9]+$ && "$2" -gt 0 ]] || bad "--time-limit needs whole seconds > 0"
                  time_limit="$2"; shift 2 ;;
    --memory-limit) need "$@"; [[ "$2" =~ ^[0-9]+$ ]] || bad "--memory-limit needs whole MB"
                    memory_limit="$2"; shift 2 ;;
    --list) need "$@"; list="$2"; shift 2 ;;
    --suite) need "$@"; suite="$2"; shift 2 ;;
    --ipc) need "$@"; ipc="$2"; shift 2 ;;
    --out) need "$@"; out="$2"; shift 2 ;;
    --timer) need "$@"; [[ "$2" == gnu || "$2" == python ]] || bad "--timer is gnu or python"
             timer="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) bad "unknown argument '$1' (see --help)" ;;
  esac
done
given=0
for x in "$list" "$suite" "$ipc"; do [[ -n "$x" ]] && given=$(( given + 1 )); done
[[ $given -le 1 ]] || bad "give at most one of --list, --suite, --ipc"
[[ -n "$suite" ]] && list="$suite/problems.txt"
[[ -z "$list" && -z "$ipc" ]] && ipc="$repo/problems/ipc"

# --- tools: checked, never installed --------------------------------------------------------------
fd_built() { [[ -x "$fd_dir/builds/release/bin/downward" && -f "$fd_dir/fast-downward.py" ]]; }
missing=()
command -v python3 >/dev/null || missing+=(python3)
if ! fd_built; then
  [[ -f "$fd_dir/fast-downward.py" ]] || command -v git >/dev/null || missing+=(git)
  command -v cmake >/dev/null || missing+=(cmake)
  command -v make >/dev/null || missing+=(make)
  command -v "${CXX:-g++}" >/dev/null || missing+=("${CXX:-g++}")
fi
if [[ $build_only -eq 0 ]]; then
  command -v timeout >/dev/null || missing+=("timeout (coreutils)")
fi
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "compare-fd.sh: missing: ${missing[*]}" >&2
  echo "  Fast Downward's build needs git, cmake, make, a C++ compiler and python3; the runs need" >&2
  echo "  python3 and timeout. On Debian/Ubuntu: sudo apt install git cmake make g++ python3 coreutils" >&2
  echo "  (this script installs nothing)." >&2
  exit 1
fi

# --- asymov-task and the problem list (checked before the long build) -----------------------------
if [[ $build_only -eq 0 ]]; then
if [[ -z "$asymov" ]]; then
  if [[ -x "$repo/build/bin/asymov-task" ]]; then asymov="$repo/build/bin/asymov-task"
  else asymov=$(command -v asymov-task || true); fi
fi
[[ -n "$asymov" && -x "$asymov" ]] || die "no asymov-task binary (build it, or give --asymov BIN)"
asymov=$(cd "$(dirname "$asymov")" && pwd)/$(basename "$asymov")
"$asymov" --version >/dev/null 2>&1 || die "$asymov does not run"

# the problem list: "domain<TAB>problem<TAB>id" lines
[[ -z "$list" || -f "$list" ]] || die "no problem list $list"
[[ -z "$ipc" || -d "$ipc" ]] || die "no IPC folder $ipc"
if [[ -z "$out" ]]; then out=$(mktemp -d "${TMPDIR:-/tmp}/asymov-compare-fd.XXXXXX")
else mkdir -p "$out"; fi
out=$(cd "$out" && pwd)
mkdir -p "$out/runs"
python3 - "$list" "$ipc" >"$out/problems.tsv" <<'EOF' || die "cannot read the problem list"
import os, sys
lst, ipc = sys.argv[1], sys.argv[2]
rows = []
def ident(prob):
    prob = os.path.abspath(prob)
    return os.path.basename(os.path.dirname(prob)) + "/" + os.path.splitext(os.path.basename(prob))[0]
if lst:
    base = os.path.dirname(os.path.abspath(lst))
    for n, line in enumerate(open(lst), 1):
        line = line.split("#", 1)[0].split()
        if not line:
            continue
        if len(line) != 2:
            sys.exit(f"{lst}:{n}: want 'domain problem'")
        d, p = (os.path.normpath(os.path.join(base, x)) for x in line)
        rows.append((d, p))
else:
    for sub in sorted(os.listdir(ipc)):
        folder = os.path.join(ipc, sub)
        if not os.path.isdir(folder):
            continue
        for f in sorted(os.listdir(folder)):
            stem, ext = os.path.splitext(f)
            if ext != ".pddl" or "domain" in stem:
                continue
            for d in (stem + "-domain.pddl", "domain-" + stem + ".pddl", "domain.pddl"):
                if os.path.isfile(os.path.join(folder, d)):
                    rows.append((os.path.abspath(os.path.join(folder, d)),
                                 os.path.abspath(os.path.join(folder, f))))
                    break
            else:
                print(f"compare-fd.sh: no domain file for {folder}/{f}, skipped", file=sys.stderr)
# natural order: blocks-4 before blocks-10
import re
key = lambda r: [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", ident(r[1]))]
for d, p in sorted(rows, key=key):
    for x in (d, p):
        if not os.path.isfile(x):
            sys.exit(f"no such file: {x}")
    print(f"{d}\t{p}\t{ident(p)}")
EOF
count=$(wc -l <"$out/problems.tsv")
[[ $count -gt 0 ]] || die "the problem list is empty"
fi

# --- Fast Downward: clone and build in the scratch folder ----------------------------------------
if ! fd_built; then
  if [[ ! -f "$fd_dir/fast-downward.py" ]]; then
    if [[ -e "$fd_dir" && -n "$(ls -A "$fd_dir" 2>/dev/null)" ]]; then
      die "$fd_dir exists and is not a Fast Downward checkout: remove it or give another --fd-dir"
    fi
    src="$fd_repo"
    # git ignores --depth for a plain local path; a file:// URL makes it a real shallow clone.
    [[ -d "$fd_repo" ]] && src="file://$(cd "$fd_repo" && pwd)"
    mkdir -p "$(dirname "$fd_dir")"
    echo "cloning Fast Downward: git clone --depth 1 $src $fd_dir"
    git clone --quiet --depth 1 "$src" "$fd_dir" || die "git clone of $src failed"
  fi
  echo "building Fast Downward in $fd_dir (./build.py release under nice; log: $fd_dir/build.log) ..."
  started=$SECONDS
  if ! (cd "$fd_dir" && nice -n 10 ./build.py release) >"$fd_dir/build.log" 2>&1; then
    tail -n 30 "$fd_dir/build.log" >&2
    die "the Fast Downward build failed (full log: $fd_dir/build.log)"
  fi
  fd_built || die "the build ended but $fd_dir/builds/release/bin/downward is not there"
  echo "built in $(( SECONDS - started )) s"
fi
fd_rev=$(git -C "$fd_dir" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "Fast Downward: $fd_dir (commit $fd_rev)"
[[ $build_only -eq 1 ]] && exit 0

# --- measurement ----------------------------------------------------------------------------------
if [[ -z "$timer" ]]; then
  if [[ -x /usr/bin/time ]] && /usr/bin/time -f '%e' true 2>/dev/null >/dev/null; then timer=gnu
  else timer=python; fi
fi
pytimer="$out/rusage.py"
cat >"$pytimer" <<'EOF'
# rusage.py OUT CMD...: wall time (time.monotonic) and peak RSS (wait4's ru_maxrss) of CMD's tree.
# CMD is started by a /bin/sh that forks it and exits; this process, a child subreaper, then waits
# for CMD. Spawned directly from here, CMD's peak would count this interpreter's ~8 MB from before
# its exec (Linux carries a process's high-water mark across exec); a fork of sh carries ~1 MB, as
# GNU time's does.
import ctypes, os, sys, time
ctypes.CDLL(None).prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER
r, w = os.pipe()
start = time.monotonic()
sh = os.posix_spawn("/bin/sh", ["sh", "-c", '"$@" & echo $! >&3', "sh"] + sys.argv[2:], os.environ,
                    file_actions=[(os.POSIX_SPAWN_DUP2, w, 3)])
os.close(w)
cmd = int(os.read(r, 64).decode() or -1)
peak, rc, wall = 0, 255, 0.0
while True:
    try:
        pid, status, ru = os.wait4(-1, 0)
    except ChildProcessError:
        break
    if pid != sh:
        peak = max(peak, ru.ru_maxrss)
    if pid == cmd:
        rc, wall = os.waitstatus_to_exitcode(status), time.monotonic() - start
        break
with open(sys.argv[1], "w") as f:
    f.write(f"{wall:.3f} {peak} {rc}\n")
sys.exit(rc if rc >= 0 else 128 - rc)
EOF

# measure PREFIX CMD...: runs CMD under `timeout` and the memory limit; PREFIX.time gets
# "wall_s peak_rss_kB exit_status", PREFIX.out / PREFIX.err the output.
measure() {
  local pre="$1"; shift
  local lim=(timeout -k 5 "$time_limit")
  (
    [[ $memory_limit -gt 0 ]] && ulimit -v $(( memory_limit * 1024 ))
    if [[ $timer == gnu ]]; then
      exec /usr/bin/time -f '%e %M %x' -o "$pre.time" "${lim[@]}" "$@"
    else
      exec "$py" "$pytimer" "$pre.time" "${lim[@]}" "$@"
    fi
  ) >"$pre.out" 2>"$pre.err" </dev/null || true
  # GNU time puts "Command exited with non-zero status N" before the format line: keep the last.
  tail -n 1 "$pre.time" >"$pre.time.tmp" 2>/dev/null && mv "$pre.time.tmp" "$pre.time"
}

# status PLANNER RC: what an unsolved run's exit status means.
status() {
  case "$1:$2" in
    *:124|*:137|*:143) echo timeout ;;
    asymov:20|fd:21|fd:23|fd:24) echo timeout ;;
    asymov:21|fd:20|fd:22) echo memout ;;
    asymov:10|fd:10|fd:11) echo unsolvable ;;
    fd:12) echo incomplete ;;
    fd:34|fd:37) echo unsupported ;;
    *) echo "error($2)" ;;
  esac
}

# validate PLANNER DOMAIN PROBLEM PLAN PREFIX: prints "length cost status".
validate() {
  local who="$1" d="$2" p="$3" plan="$4" pre="$5" rc
  rc=$(awk '{print $3}' "$pre.time" 2>/dev/null || echo 255)
  [[ -n "$rc" ]] || rc=255
  if [[ -s "$plan" ]] && "$asymov" validate "$d" "$p" "$plan" >"$pre.validate" 2>&1; then
    local len cost
    len=$(grep -cv '^[[:space:]]*\(;.*\)\{0,1\}$' "$plan" || true)
    cost=$(sed -n 's/.*cost = \([0-9.]*\).*/\1/p' "$pre.validate" | head -n 1)
    echo "$len ${cost:--} solved"
  elif [[ -s "$plan" ]]; then
    echo "- - invalid"
  else
    echo "- - $(status "$who" "$rc")"
  fi
}

fd_py="$fd_dir/fast-downward.py"
# The interpreter itself, not a wrapper such as a pyenv shim (which would add ~0.1-0.5 s to every
# Fast Downward run); the driver starts the translator with the same one.
py=$(python3 -c 'import sys; print(sys.executable)')
tsv="$out/results.tsv"
printf 'problem\tasymov_s\tasymov_kb\tasymov_len\tasymov_cost\tasymov_status\tfd_s\tfd_kb\tfd_len\tfd_cost\tfd_status\tfd_translate_s\tfd_search_s\n' >"$tsv"
echo "comparing on $count problems: time limit $time_limit s, memory limit" \
  "$([[ $memory_limit -gt 0 ]] && echo "$memory_limit MB" || echo none), timer $timer; output in $out"
i=0
while IFS=$'\t' read -r dom prob id; do
  i=$(( i + 1 ))
  run="$out/runs/${id//\//__}"
  rm -f "$run".*
  # Fast Downward: translator and search under one driver; it writes the plan itself. Runs in its
  # own folder because the driver leaves output.sas in the working directory.
  mkdir -p "$run.fd.cwd"
  (cd "$run.fd.cwd" && measure "$run.fd" "$py" "$fd_py" --plan-file "$run.fd.plan" \
     --alias lama-first "$dom" "$prob")
  rm -rf "$run.fd.cwd"
  if [[ ! -s "$run.fd.plan" ]]; then   # anytime configurations write PLAN.1, PLAN.2, ...
    n=1
    while [[ -s "$run.fd.plan.$(( n + 1 ))" ]]; do n=$(( n + 1 )); done
    [[ -s "$run.fd.plan.$n" ]] && cp "$run.fd.plan.$n" "$run.fd.plan"
  fi
  measure "$run.asymov" "$asymov" plan --search lama --time-limit "$time_limit" \
    -o "$run.asymov.plan" "$dom" "$prob"
  read -r a_len a_cost a_st < <(validate asymov "$dom" "$prob" "$run.asymov.plan" "$run.asymov")
  read -r f_len f_cost f_st < <(validate fd "$dom" "$prob" "$run.fd.plan" "$run.fd")
  read -r a_s a_kb _ <"$run.asymov.time" || { a_s=-; a_kb=-; }
  read -r f_s f_kb _ <"$run.fd.time" || { f_s=-; f_kb=-; }
  # Fast Downward's own split (its log): the translator's wall time ("Done! [.. s wall-clock]")
  # and the search component's "Total time" (wall: reading output.sas, landmarks, search).
  f_tr=$(sed -n 's/^Done! \[.*CPU, \([0-9.]*\)s wall-clock\]/\1/p' "$run.fd.out" | tail -n 1)
  f_se=$(sed -n 's/.*\] Total time: \([0-9.]*\)s$/\1/p' "$run.fd.out" | tail -n 1)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$a_s" "$a_kb" "$a_len" \
    "$a_cost" "$a_st" "$f_s" "$f_kb" "$f_len" "$f_cost" "$f_st" "${f_tr:--}" "${f_se:--}" >>"$tsv"
  printf '[%d/%d] %-36s asymov %-10s %7ss  FD %-10s %7ss\n' "$i" "$count" "$id" "$a_st" "$a_s" \
    "$f_st" "$f_s" >&2
done <"$out/problems.tsv"

# --- table and summary ----------------------------------------------------------------------------
python3 - "$tsv" "$out" "$time_limit" "$memory_limit" "$timer" "$asymov" "$fd_rev" \
  "$("$asymov" --version 2>&1 | head -n 1)" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$(hostname)" \
  "$(nproc) cores" <<'EOF'
import csv, math, os, statistics, sys
tsv, out, tlim, mlim, timer, asymov, fd_rev, a_ver, date, host, cores = sys.argv[1:]
rows = list(csv.DictReader(open(tsv), delimiter="\t"))
def num(x):
    try: return float(x)
    except ValueError: return None
def mb(kb):
    v = num(kb); return None if v is None else v / 1024
FLOOR = 0.01   # GNU time's resolution: a 0.00 s run counts as 0.01 s in a ratio
table = []
for r in rows:
    a_ok, f_ok = r["asymov_status"] == "solved", r["fd_status"] == "solved"
    a_s, f_s, a_mb, f_mb = num(r["asymov_s"]), num(r["fd_s"]), mb(r["asymov_kb"]), mb(r["fd_kb"])
    tr = mr = None
    if a_ok and f_ok:
        tr = max(a_s, FLOOR) / max(f_s, FLOOR)
        mr = a_mb / f_mb
    table.append(dict(problem=r["problem"],
        asymov_s=a_s, asymov_mb=a_mb, asymov_len=r["asymov_len"], asymov_cost=r["asymov_cost"],
        asymov=r["asymov_status"],
        fd_s=f_s, fd_mb=f_mb, fd_len=r["fd_len"], fd_cost=r["fd_cost"], fd=r["fd_status"],
        fd_translate_s=num(r["fd_translate_s"]), fd_search_s=num(r["fd_search_s"]),
        time_ratio=tr, mem_ratio=mr))
f = lambda v, p: "-" if v is None else f"{v:.{p}f}"
cols = ["problem", "asymov s", "asymov MB", "asymov len", "asymov", "FD s", "FD MB", "FD len", "FD",
        "time ratio", "mem ratio"]
cells = [[t["problem"], f(t["asymov_s"], 2), f(t["asymov_mb"], 1), t["asymov_len"], t["asymov"],
          f(t["fd_s"], 2), f(t["fd_mb"], 1), t["fd_len"], t["fd"],
          f(t["time_ratio"], 3), f(t["mem_ratio"], 2)] for t in table]
n = len(table)
a_sol = sum(t["asymov"] == "solved" for t in table)
f_sol = sum(t["fd"] == "solved" for t in table)
common = [t for t in table if t["time_ratio"] is not None]
c = len(common)
pct = lambda k: f"{100 * k / c:.0f}%" if c else "-"
gmean = lambda v: math.exp(sum(map(math.log, v)) / len(v)) if v else None
tr = [t["time_ratio"] for t in common]; mr = [t["mem_ratio"] for t in common]
faster = sum(t["asymov_s"] <= t["fd_s"] for t in common)
smaller = sum(t["asymov_mb"] <= t["fd_mb"] for t in common)
shorter = sum(int(t["asymov_len"]) <= int(t["fd_len"]) for t in common)
split = [t for t in table if t["fd"] == "solved" and t["fd_translate_s"] is not None
         and t["fd_search_s"] is not None]
trs = [t["fd_translate_s"] for t in split]
ses = [t["fd_search_s"] for t in split]
rest = [t["fd_s"] - t["fd_translate_s"] - t["fd_search_s"] for t in split]
med = lambda v, p: f(statistics.median(v) if v else None, p)
vs_search = sum(t["fd_search_s"] is not None and t["asymov_s"] <= t["fd_search_s"] for t in common)
summary = [
    f"problems: {n}; time limit {tlim} s, memory limit {mlim + ' MB' if mlim != '0' else 'none'}, timer {timer}",
    f"solved: asymov {a_sol}/{n}, Fast Downward {f_sol}/{n}, both {c}",
    f"asymov only: {', '.join(t['problem'] for t in table if t['asymov'] == 'solved' and t['fd'] != 'solved') or '-'}",
    f"FD only: {', '.join(t['problem'] for t in table if t['fd'] == 'solved' and t['asymov'] != 'solved') or '-'}",
    f"time (both solved): asymov <= FD on {faster}/{c} ({pct(faster)}); ratio asymov/FD median "
    f"{f(statistics.median(tr) if tr else None, 3)}, geometric mean {f(gmean(tr), 3)}, "
    f"max {f(max(tr) if tr else None, 3)}",
    f"memory (both solved): asymov peak <= FD's on {smaller}/{c} ({pct(smaller)}); ratio asymov/FD "
    f"median {f(statistics.median(mr) if mr else None, 2)}, geometric mean {f(gmean(mr), 2)}, "
    f"max {f(max(mr) if mr else None, 2)}",
    f"plan length (both solved): asymov <= FD on {shorter}/{c} ({pct(shorter)})",
    f"FD's own split (its log; median over its solved runs): translator {med(trs, 3)} s, search "
    f"component {med(ses, 3)} s, the rest of its wall time (driver and translator Python start-up, "
    f"process starts) {med(rest, 3)} s; asymov's whole run <= FD's search component alone on "
    f"{vs_search}/{c} ({pct(vs_search)})",
]
w = [max(len(str(x)) for x in col) for col in zip(cols, *cells)]
line = lambda xs: "  ".join(str(x).ljust(w[0]) if i == 0 else str(x).rjust(w[i])
                            for i, x in enumerate(xs))
print(line(cols)); print(line("-" * k for k in w))
for row in cells: print(line(row))
print(); print("\n".join(summary))
with open(os.path.join(out, "results.csv"), "w", newline="") as fh:
    wr = csv.writer(fh)
    keys = list(table[0].keys())
    wr.writerow(keys)
    for t in table:
        wr.writerow(["" if t[k] is None else (f"{t[k]:.4g}" if isinstance(t[k], float) else t[k])
                     for k in keys])
with open(os.path.join(out, "results.md"), "w") as fh:
    fh.write(f"{date}, {host} ({cores}). asymov: `{asymov}` ({a_ver}), `plan --search lama`; "
             f"Fast Downward commit {fd_rev}, `--alias lama-first`. Times in s (wall clock), "
             f"memory = peak RSS in MB, ratios asymov/FD.\n\n")
    fh.write("| " + " | ".join(cols) + " |\n|" + "|".join("---" if i == 0 else "---:" for i in range(len(cols))) + "|\n")
    for row in cells: fh.write("| " + " | ".join(map(str, row)) + " |\n")
    fh.write("\n" + "\n".join("- " + s for s in summary) + "\n")
print(f"\nwritten: {out}/results.tsv, results.csv, results.md; plans and logs in {out}/runs")
EOF
