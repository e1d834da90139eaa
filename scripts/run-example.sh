#!/usr/bin/env bash
# The main job: the example of model.md section 5, end to end. Installs what is missing, builds,
# computes the nominal lengths and forces (IK), then the extremal positioning errors for the
# three cable materials with E in [0.8 E, E]: the vertex enumeration's candidates, then the
# interval-certified extrema, each as one table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
bin=build/cdprbound
echo
"$bin" ik --case data/cases/paper-nitrile-1kg.json
echo
for m in nitrile nylon aramid; do "$bin" extrema --case "data/cases/paper-$m-1kg.json" --json > "build/extrema-$m.json"; done
python3 scripts/extrema_table.py build/extrema-nitrile.json build/extrema-nylon.json build/extrema-aramid.json
echo
for m in nitrile nylon aramid; do "$bin" certify --case "data/cases/paper-$m-1kg.json" --json > "build/certify-$m.json"; done
python3 scripts/extrema_table.py build/certify-nitrile.json build/certify-nylon.json build/certify-aramid.json
