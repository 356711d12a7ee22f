#!/usr/bin/env bash
# The --budget model and its check (docs/budget-model.md, docs/budget.md):
# times the model's pass configurations on the sweep's scenes at 32x32,
# 128x128 and 512x512 (build/vsl-budget-cost, cached in build/budget-cost/;
# delete a CSV to remeasure; about 20 minutes in all) and the VSL pilot on each scene
# (build/budget-cost/pilot-*.csv, 16 passes, 2-7 s a scene), fits the
# model's cost to them and its error to the tradeoff sweep's CSVs (bash tools/tradeoff.sh first; the
# printed constants belong in src/render/budget_model.h), then runs
# --budget 2, 8 and 30 s on the sweep's scenes, with each of the sweep's three
# seeds, against the sweep at those times, and redraws the sweep's plots
# (docs/images/tradeoff-*.png, docs/tradeoff.md) with those runs on them.
# VSL_BUDGET_RES=512: no fit; --budget 20 and 60 s on kitchen, hall and
# tableau against the 512x512 sweep (VSL_TRADEOFF_RES=512 bash
# tools/tradeoff.sh first), into docs/budget-512.md, and the sweep's plots
# and docs/tradeoff-512.md with the budget's runs on them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
res=${VSL_BUDGET_RES:-128}
if [ "$res" != 128 ]; then
  status=0
  /usr/bin/python3 tools/budget_eval.py --res "$res" --sweeps "build/tradeoff-$res" \
    --scenes "kitchen hall tableau" --budgets "20 60" --out "docs/budget-$res.md" \
    --csv "build/tradeoff-$res/budget-runs.csv" || status=$?
  # The sweep's plots and tables again, with the budget's runs on them.
  /usr/bin/python3 tools/plot_tradeoff.py "build/tradeoff-$res"/tradeoff-*.csv "build/tradeoff-$res/budget-runs.csv" \
    --out "docs/images/tradeoff-$res" --table "docs/tradeoff-$res.md"
  exit $status
fi
scenes=$(ls build/tradeoff/tradeoff-*.csv | sed 's|.*/tradeoff-||; s|\.csv$||')
for s in $scenes; do
  for r in 32 128 512; do
    [ -f "build/budget-cost/cost-$s-$r.csv" ] || build/vsl-budget-cost "$s" --res "$r" --out build/budget-cost
  done
  [ -f "build/budget-cost/pilot-$s.csv" ] || build/vsl-budget-cost "$s" --pilot 16 --out build/budget-cost
done
/usr/bin/python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv --cost build/budget-cost/cost-*.csv \
  --pilot build/budget-cost/pilot-*.csv --doc docs/budget-model.md
status=0
/usr/bin/python3 tools/budget_eval.py --scenes "$(echo $scenes)" --seeds "1 2 3" --out docs/budget.md \
  --csv build/tradeoff/budget-runs.csv || status=$?
# The sweep's plots and tables again, with the budget's runs on them.
/usr/bin/python3 tools/plot_tradeoff.py build/tradeoff/tradeoff-*.csv build/tradeoff/budget-runs.csv \
  --out docs/images --table docs/tradeoff.md
exit $status
