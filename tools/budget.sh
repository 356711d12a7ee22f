#!/usr/bin/env bash
# The --budget model and its check (docs/budget-model.md, docs/budget.md):
# fits the model to the tradeoff sweep's CSVs (bash tools/tradeoff.sh first;
# the printed constants belong in src/render/budget_model.h), then runs
# --budget 2, 8 and 30 s on the sweep's scenes against the sweep at those times.
# VSL_BUDGET_RES=512: no fit; --budget 20 and 60 s on kitchen, hall and
# tableau against the 512x512 sweep (VSL_TRADEOFF_RES=512 bash
# tools/tradeoff.sh first), into docs/budget-512.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
res=${VSL_BUDGET_RES:-128}
if [ "$res" != 128 ]; then
  /usr/bin/python3 tools/budget_eval.py --res "$res" --sweeps "build/tradeoff-$res" \
    --scenes "kitchen hall tableau" --budgets "20 60" --out "docs/budget-$res.md"
  exit
fi
/usr/bin/python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --doc docs/budget-model.md
/usr/bin/python3 tools/budget_eval.py --out docs/budget.md
