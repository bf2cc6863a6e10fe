#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, and plans the paper's fork-lift problem
# (B1, two rooms relay) on the embedded default, then re-checks the plan with the independent validator.
# Usage: deploy/demo.sh [--seed N] [--carlike]
set -euo pipefail
cd "$(dirname "$0")/.."
seed=1
scene=problems/b1/scene.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed="$2"; shift 2 ;;
    --carlike) scene=problems/b1/scene-carlike.yaml; shift ;;
    *) echo "usage: deploy/demo.sh [--seed N] [--carlike]" >&2; exit 30 ;;
  esac
done
deploy/install-deps.sh
deploy/build.sh release
mkdir -p out
build/bin/asymov plan "$scene" problems/b1/domain.pddl problems/b1/problem.pddl \
  -o out/b1-plan.json --svg out/b1-plan.svg --html out/b1-plan.html --seed "$seed" --time-limit 120
echo "--- independent validation of out/b1-plan.json"
build/bin/asymov validate out/b1-plan.json
echo "plan: $(pwd)/out/b1-plan.json   picture: $(pwd)/out/b1-plan.svg   viewer: $(pwd)/out/b1-plan.html"
