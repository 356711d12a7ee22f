#!/usr/bin/env bash
# The --budget model and its check (docs/budget-model.md, docs/budget.md):
# fits the model to the tradeoff sweep's CSVs (bash tools/tradeoff.sh first;
# the printed constants belong in src/render/budget_model.h), then runs
# --budget 2, 8 and 30 s on the sweep's scenes against the sweep at those times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
/usr/bin/python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --doc docs/budget-model.md
/usr/bin/python3 tools/budget_eval.py --out docs/budget.md
