#!/usr/bin/env python3
"""deploy/ipc-gen.py - seeded, reproducible IPC-style problem generators (issue #19).

Writes PDDL problems for three IPC domains, for the domain files shipped in problems/ipc:

  blocks     problems/ipc/blocks/domain.pddl (4-op BLOCKS): --size N blocks. The initial state and
             the goal state are each drawn uniformly from all states of N blocks (any set of
             towers), as bwstates (Slaney & Thiebaux), which made the IPC 2000 problems, does; the
             goal is the goal state's (on x y) facts, so every problem is solvable.
  gripper    problems/ipc/gripper/domain.pddl (gripper-strips): --size N balls, all in rooma with
             the robot, to be brought to roomb (the IPC 1998 generator's task; it has no randomness,
             the seed only shuffles the order objects and facts are listed in).
  logistics  problems/ipc/logistics00/domain.pddl (logistics): --size C cities, as the IPC 2000
             track: each city has --city-size locations (default 2) of which one is its airport,
             and one truck; --airplanes (default max(1, round(C/3))) start at random airports;
             --packages (default 3 per city) start at random locations and have random goal
             locations. Every city has an airport and a truck, so every problem is solvable.

Usage:
  deploy/ipc-gen.py --domain blocks --size 50 --seed 1 > p.pddl
  deploy/ipc-gen.py --suite DIR [--seed K] [--count N]
      writes DIR/{blocks,gripper,logistics}/ with the domain file copied beside the problems
      (blocks 10,20,30,40,50; gripper 20,40,60,80,100; logistics 5,8,10,12,15 cities, N instances
      of each, seeds K..K+N-1) and DIR/problems.txt: one "domain problem" line per problem,
      relative to DIR (what deploy/compare-fd.sh --suite DIR reads).

The same arguments give the same files, on any machine and Python 3 version: each instance's
random generator is seeded with the string "domain/size/seed".
"""
import argparse
import math
import os
import random
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DOMAIN_FILES = {  # relative to --domains (default: problems/ipc of this source tree)
    "blocks": "blocks/domain.pddl",
    "gripper": "gripper/domain.pddl",
    "logistics": "logistics00/domain.pddl",
}
SUITE = {
    "blocks": [10, 20, 30, 40, 50],
    "gripper": [20, 40, 60, 80, 100],
    "logistics": [5, 8, 10, 12, 15],
}


def rng_for(domain, size, seed):
    return random.Random(f"{domain}/{size}/{seed}")


def wrap(items, indent, width=96):
    """Space-separated items, wrapped to lines of at most width characters."""
    lines, line = [], indent
    for item in items:
        if len(line) + len(item) + 1 > width and line.strip():
            lines.append(line.rstrip())
            line = indent
        line += item + " "
    if line.strip():
        lines.append(line.rstrip())
    return "\n".join(lines)


def problem_text(name, domain, objects, init, goal):
    return (f"(define (problem {name})\n"
            f"  (:domain {domain})\n"
            f"  (:objects\n{wrap(objects, '    ')})\n"
            f"  (:init\n{wrap(init, '    ')})\n"
            f"  (:goal (and\n{wrap(goal, '    ')})))\n")


# --- blocksworld ---------------------------------------------------------------------------------

def lah_row(n):
    """L(n, k) for k = 0..n: the number of ways to arrange n labelled blocks as k towers."""
    return [0 if k == 0 else math.comb(n - 1, k - 1) * math.factorial(n) // math.factorial(k)
            for k in range(n + 1)]


def random_state(blocks, rng):
    """A blocksworld state drawn uniformly from all states: a list of towers, bottom first.

    There are L(n,k) states with k towers; a uniformly random permutation cut at k-1 uniformly
    chosen places gives each of them with the same probability (k! cut permutations per state),
    so drawing k with probability L(n,k) / sum_k L(n,k) first makes the state uniform."""
    n = len(blocks)
    weights = lah_row(n)
    r = rng.randrange(sum(weights))
    k = 0
    while r >= weights[k]:
        r -= weights[k]
        k += 1
    order = blocks[:]
    rng.shuffle(order)
    cuts = sorted(rng.sample(range(1, n), k - 1))
    bounds = [0] + cuts + [n]
    return [order[bounds[i]:bounds[i + 1]] for i in range(k)]


def blocks_problem(size, seed):
    if size < 2:
        sys.exit("ipc-gen.py: blocks needs --size >= 2")
    rng = rng_for("blocks", size, seed)
    blocks = [f"b{i}" for i in range(1, size + 1)]
    start = random_state(blocks, rng)
    while True:  # a goal with at least one (on x y) that does not already hold
        goal_state = random_state(blocks, rng)
        goal_on = {(t[i + 1], t[i]) for t in goal_state for i in range(len(t) - 1)}
        start_on = {(t[i + 1], t[i]) for t in start for i in range(len(t) - 1)}
        if goal_on - start_on:
            break
    init = ["(handempty)"]
    for tower in start:
        init.append(f"(ontable {tower[0]})")
        init += [f"(on {tower[i + 1]} {tower[i]})" for i in range(len(tower) - 1)]
        init.append(f"(clear {tower[-1]})")
    goal = [f"(on {x} {y})" for tower in goal_state
            for x, y in ((tower[i + 1], tower[i]) for i in range(len(tower) - 1))]
    return problem_text(f"blocks-{size}-{seed}", "BLOCKS", blocks, init, goal)


# --- gripper -------------------------------------------------------------------------------------

def gripper_problem(size, seed):
    if size < 1:
        sys.exit("ipc-gen.py: gripper needs --size >= 1")
    rng = rng_for("gripper", size, seed)
    balls = [f"ball{i}" for i in range(1, size + 1)]
    objects = ["rooma", "roomb", "left", "right"] + balls
    init = ["(room rooma)", "(room roomb)", "(gripper left)", "(gripper right)", "(at-robby rooma)",
            "(free left)", "(free right)"]
    init += [f"(ball {b})" for b in balls] + [f"(at {b} rooma)" for b in balls]
    goal = [f"(at {b} roomb)" for b in balls]
    for part in (objects, init, goal):
        rng.shuffle(part)
    return problem_text(f"gripper-{size}-{seed}", "gripper-strips", objects, init, goal)


# --- logistics -----------------------------------------------------------------------------------

def logistics_problem(cities, seed, airplanes=None, packages=None, city_size=2):
    if cities < 1 or city_size < 1:
        sys.exit("ipc-gen.py: logistics needs --size >= 1 cities of --city-size >= 1")
    airplanes = max(1, round(cities / 3)) if airplanes is None else airplanes
    packages = 3 * cities if packages is None else packages
    if airplanes < 1 and cities > 1:
        sys.exit("ipc-gen.py: logistics with several cities needs --airplanes >= 1")
    rng = rng_for("logistics", f"{cities}-{airplanes}-{packages}-{city_size}", seed)
    city = [f"cit{c}" for c in range(1, cities + 1)]
    airport = [f"apt{c}" for c in range(1, cities + 1)]
    # the non-airport locations of each city: pos<c> when there is one, pos<c>-<j> otherwise
    pos = [[f"pos{c}" if city_size == 2 else f"pos{c}-{j}" for j in range(1, city_size)]
           for c in range(1, cities + 1)]
    locs = [[airport[c]] + pos[c] for c in range(cities)]
    all_locs = [l for ls in locs for l in ls]
    trucks = [f"tru{c}" for c in range(1, cities + 1)]
    planes = [f"apn{a}" for a in range(1, airplanes + 1)]
    objs = [f"obj{p}" for p in range(1, packages + 1)]
    objects = planes + trucks + city + all_locs + objs
    init = [f"(city {c})" for c in city] + [f"(location {l})" for l in all_locs]
    init += [f"(airport {a})" for a in airport] + [f"(truck {t})" for t in trucks]
    init += [f"(airplane {a})" for a in planes] + [f"(package {o})" for o in objs]
    init += [f"(in-city {l} {city[c]})" for c in range(cities) for l in locs[c]]
    init += [f"(at {trucks[c]} {rng.choice(locs[c])})" for c in range(cities)]
    init += [f"(at {a} {rng.choice(airport)})" for a in planes]
    init += [f"(at {o} {rng.choice(all_locs)})" for o in objs]
    goal = [f"(at {o} {rng.choice(all_locs)})" for o in objs]
    return problem_text(f"logistics-{cities}-{seed}", "logistics", objects, init, goal)


def generate(domain, size, seed, args=None):
    if domain == "blocks":
        return blocks_problem(size, seed)
    if domain == "gripper":
        return gripper_problem(size, seed)
    extra = {}
    if args is not None:
        extra = dict(airplanes=args.airplanes, packages=args.packages, city_size=args.city_size)
    return logistics_problem(size, seed, **extra)


def write_suite(folder, seed, count, domains_dir):
    lines = []
    for domain, sizes in SUITE.items():
        src = os.path.join(domains_dir, DOMAIN_FILES[domain])
        if not os.path.isfile(src):
            sys.exit(f"ipc-gen.py: no domain file {src} (give --domains DIR: problems/ipc)")
        os.makedirs(os.path.join(folder, domain), exist_ok=True)
        shutil.copyfile(src, os.path.join(folder, domain, "domain.pddl"))
        for size in sizes:
            for s in range(seed, seed + count):
                name = f"{domain}/{domain}-{size}-{s}.pddl"
                with open(os.path.join(folder, name), "w") as f:
                    f.write(generate(domain, size, s))
                lines.append(f"{domain}/domain.pddl {name}")
    with open(os.path.join(folder, "problems.txt"), "w") as f:
        f.write("# domain problem (relative to this folder); written by deploy/ipc-gen.py --suite"
                f" --seed {seed} --count {count}\n")
        f.write("\n".join(lines) + "\n")
    print(f"ipc-gen.py: {len(lines)} problems in {folder} (list: {folder}/problems.txt)",
          file=sys.stderr)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--domain", choices=sorted(DOMAIN_FILES), help="write one problem to stdout")
    p.add_argument("--size", type=int, help="blocks, balls or cities")
    p.add_argument("--seed", type=int, default=1, help="default 1")
    p.add_argument("--airplanes", type=int, help="logistics: default max(1, round(cities/3))")
    p.add_argument("--packages", type=int, help="logistics: default 3 per city")
    p.add_argument("--city-size", type=int, default=2, help="logistics: locations per city, "
                   "the airport included (default 2)")
    p.add_argument("--suite", metavar="DIR", help="write the standard suite into DIR")
    p.add_argument("--count", type=int, default=1, help="suite: instances per size (default 1)")
    p.add_argument("--domains", metavar="DIR", default=os.path.join(HERE, "..", "problems", "ipc"),
                   help="where the domain files are (default: problems/ipc of this tree)")
    args = p.parse_args()
    if args.suite:
        if args.domain or args.size:
            p.error("--suite writes the whole suite: no --domain / --size with it")
        if args.count < 1:
            p.error("--count must be >= 1")
        write_suite(args.suite, args.seed, args.count, os.path.normpath(args.domains))
    elif args.domain and args.size is not None:
        sys.stdout.write(generate(args.domain, args.size, args.seed, args))
    else:
        p.error("give --domain D --size N [--seed K], or --suite DIR")


if __name__ == "__main__":
    main()
