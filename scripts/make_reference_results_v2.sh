#!/usr/bin/env bash
# Reference results on the frozen v2 `val` split (60 houses, 300 episodes) for the full agent
# (offline `prior` scorer), the frontier and random baselines and the oracle, with the default
# configuration (2-D GPS, the learned RGB-D detector).
#
#   scripts/make_reference_results_v2.sh [agent ...]     # default: oracle frontier full random
#   scripts/make_reference_results_v2.sh full_gt_noisy frontier_gt_noisy random_gt_noisy
#
# An agent name ending in _gt_noisy runs that agent with the semantic sensor through its noise
# model instead (agent.detector=gt_noisy, the perception ablation); each is compared with its
# default twin in results/val/detectors/<agent>/ (paired differences on the same episodes).
# full_storeys and frontier_storeys run the storey-aware presets (configs/<name>.yaml: 3-D GPS,
# one map per storey); they are compared with each other in results/val/storey_presets/, and
# full_storeys with the default 2-D full in results/val/storey_ablation/ (their _gt_noisy twins
# in storey_presets_gt_noisy/ and storey_ablation_gt_noisy/).
#
# Runs go to runs/val-<agent>/ (resumable: rerun the script after a crash); each run's wall time
# is printed; only config.yaml, episodes.jsonl and the report tables are copied into
# results/val/, then the comparison (with paired differences) is regenerated from what is there.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v objnav-bench > /dev/null || { echo "objnav-bench not found: pip install -e . (or activate the venv)" >&2; exit 2; }
dest=results/val
agents=("$@")
[ ${#agents[@]} -gt 0 ] || agents=(oracle frontier full random)
for agent in "${agents[@]}"; do
  start=$(date +%s)
  base="${agent%_gt_noisy}"
  extra=()
  [ "${base}" = "${agent}" ] || extra=(agent.detector=gt_noisy)
  if [ "${base%_storeys}" != "${base}" ]; then
    extra+=(--config "configs/${base}.yaml")
    base="${base%_storeys}"
  fi
  objnav-bench run --split val --agent "${base}" --workers 2 --no-progress \
    --out "runs/val-${agent}" "${extra[@]}" > /dev/null
  echo "${agent}: $(( $(date +%s) - start )) s"
  mkdir -p "${dest}/${agent}"
  cp "runs/val-${agent}/config.yaml" "runs/val-${agent}/episodes.jsonl" "${dest}/${agent}/"
  objnav-bench report "${dest}/${agent}" --out "${dest}/${agent}/report" > /dev/null 2>&1
done
runs=()
for agent in full frontier random oracle; do
  [ -d "${dest}/${agent}" ] && runs+=("${dest}/${agent}")
done
objnav-bench compare "${runs[@]}" \
  --title "v2 val (300 episodes): full agent (offline prior scorer) vs baselines" \
  --out "${dest}" > /dev/null
python scripts/breakdown.py "${runs[@]}" --episodes episodes/val.json.gz \
  --out "${dest}/storeys.md" > /dev/null
python scripts/breakdown.py "${runs[@]}" --episodes episodes/val.json.gz --by d0 \
  --out "${dest}/d0.md" > /dev/null
for agent in full frontier random full_storeys frontier_storeys; do  # gt_noisy run minus the learned default
  [ -d "${dest}/${agent}_gt_noisy" ] && [ -d "${dest}/${agent}" ] || continue
  objnav-bench compare "${dest}/${agent}_gt_noisy" "${dest}/${agent}" \
    --title "v2 val (300 episodes): ${agent}, gt_noisy vs the learned detector (default)" \
    --out "${dest}/detectors/${agent}" > /dev/null
done
if [ -d "${dest}/full_storeys" ] && [ -d "${dest}/frontier_storeys" ]; then
  objnav-bench compare "${dest}/full_storeys" "${dest}/frontier_storeys" \
    --title "v2 val (300 episodes): storey-aware presets (3-D GPS), full vs frontier" \
    --out "${dest}/storey_presets" > /dev/null
  # the storeys ablation: the same full agent without a 3-D GPS (one map for every floor)
  [ -d "${dest}/full" ] && objnav-bench compare "${dest}/full_storeys" "${dest}/full" \
    --title "v2 val (300 episodes): full with storeys (3-D GPS, per-storey maps) vs the default 2-D full" \
    --out "${dest}/storey_ablation" > /dev/null
  python scripts/breakdown.py "${dest}/full_storeys" "${dest}/frontier_storeys" \
    --episodes episodes/val.json.gz --out "${dest}/storey_presets/storeys.md" > /dev/null
fi
if [ -d "${dest}/full_storeys_gt_noisy" ] && [ -d "${dest}/frontier_storeys_gt_noisy" ]; then
  objnav-bench compare "${dest}/full_storeys_gt_noisy" "${dest}/frontier_storeys_gt_noisy" \
    --title "v2 val (300 episodes): storey-aware presets with gt_noisy, full vs frontier" \
    --out "${dest}/storey_presets_gt_noisy" > /dev/null
  python scripts/breakdown.py "${dest}/full_storeys_gt_noisy" "${dest}/frontier_storeys_gt_noisy" \
    --episodes episodes/val.json.gz --out "${dest}/storey_presets_gt_noisy/storeys.md" > /dev/null
  [ -d "${dest}/full_gt_noisy" ] && objnav-bench compare "${dest}/full_storeys_gt_noisy" \
    "${dest}/full_gt_noisy" \
    --title "v2 val (300 episodes), gt_noisy: full with storeys (3-D GPS, per-storey maps) vs the 2-D full" \
    --out "${dest}/storey_ablation_gt_noisy" > /dev/null
fi
echo "${dest}: written (summary.md, compare.csv, compare.tex, paired.*, storeys.md, d0.md, <agent>/report/)"
