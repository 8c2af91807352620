#!/usr/bin/env bash
# Reference results on the frozen v2 `val` split (60 houses, 300 episodes) for the full agent
# (offline `prior` scorer), the frontier and random baselines and the oracle, with the default
# configuration (2-D GPS, the learned RGB-D detector); SPLIT=val_hard makes the hard tier's.
#
#   scripts/make_reference_results_v2.sh [agent ...]     # default: oracle frontier full random
#   scripts/make_reference_results_v2.sh full_gt_noisy frontier_gt_noisy random_gt_noisy
#   SPLIT=val_hard WORKERS=1 scripts/make_reference_results_v2.sh oracle frontier full random
#
# An agent name ending in _gt_noisy runs that agent with the semantic sensor through its noise
# model instead (agent.detector=gt_noisy, the perception ablation); each is compared with its
# default twin in results/val/detectors/<agent>/ (paired differences on the same episodes).
# full_storeys and frontier_storeys run the storey-aware presets (configs/<name>.yaml: 3-D GPS,
# one map per storey); they are compared with each other in results/val/storey_presets/, and
# full_storeys with the default 2-D full in results/val/storey_ablation/ (their _gt_noisy twins
# in storey_presets_gt_noisy/ and storey_ablation_gt_noisy/).
#
# Runs go to runs/<split>-<agent>/ (resumable: rerun the script after a crash); each run's wall
# time is printed; only config.yaml, episodes.jsonl and the report tables are copied into
# results/<split>/, then the comparison (with paired differences) is regenerated from what is
# there.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v objnav-bench > /dev/null || { echo "objnav-bench not found: pip install -e . (or activate the venv)" >&2; exit 2; }
split="${SPLIT:-val}"
workers="${WORKERS:-2}"
label="v2 val"
[ "${split}" = val ] || label="${split}"
dest="results/${split}"
episodes="episodes/${split}.json.gz"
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
  objnav-bench run --split "${split}" --agent "${base}" --workers "${workers}" --no-progress \
    --out "runs/${split}-${agent}" "${extra[@]}" > /dev/null
  echo "${agent}: $(( $(date +%s) - start )) s"
  mkdir -p "${dest}/${agent}"
  cp "runs/${split}-${agent}/config.yaml" "runs/${split}-${agent}/episodes.jsonl" "${dest}/${agent}/"
  objnav-bench report "${dest}/${agent}" --out "${dest}/${agent}/report" > /dev/null 2>&1
done
runs=()
for agent in full frontier random oracle; do
  [ -d "${dest}/${agent}" ] && runs+=("${dest}/${agent}")
done
objnav-bench compare "${runs[@]}" \
  --title "${label} (300 episodes): full agent (offline prior scorer) vs baselines" \
  --out "${dest}" > /dev/null
python scripts/breakdown.py "${runs[@]}" --episodes "${episodes}" \
  --out "${dest}/storeys.md" > /dev/null
python scripts/breakdown.py "${runs[@]}" --episodes "${episodes}" --by d0 \
  --out "${dest}/d0.md" > /dev/null
for agent in full frontier random full_storeys frontier_storeys; do  # gt_noisy run minus the learned default
  [ -d "${dest}/${agent}_gt_noisy" ] && [ -d "${dest}/${agent}" ] || continue
  objnav-bench compare "${dest}/${agent}_gt_noisy" "${dest}/${agent}" \
    --title "${label} (300 episodes): ${agent}, gt_noisy vs the learned detector (default)" \
    --out "${dest}/detectors/${agent}" > /dev/null
done
# the storey presets compared with each other, and full_storeys with the same full agent
# without a 3-D GPS (one map for every floor: the storeys ablation), per detector
storey_tables() {  # suffix ("" or _gt_noisy), presets title, ablation title
  local s="$1"
  [ -d "${dest}/full_storeys$s" ] && [ -d "${dest}/frontier_storeys$s" ] || return 0
  objnav-bench compare "${dest}/full_storeys$s" "${dest}/frontier_storeys$s" \
    --title "$2" --out "${dest}/storey_presets$s" > /dev/null
  if [ -d "${dest}/full$s" ]; then
    objnav-bench compare "${dest}/full_storeys$s" "${dest}/full$s" \
      --title "$3" --out "${dest}/storey_ablation$s" > /dev/null
  fi
  python scripts/breakdown.py "${dest}/full_storeys$s" "${dest}/frontier_storeys$s" \
    --episodes "${episodes}" --out "${dest}/storey_presets$s/storeys.md" > /dev/null
}
storey_tables "" \
  "${label} (300 episodes): storey-aware presets (3-D GPS), full vs frontier" \
  "${label} (300 episodes): full with storeys (3-D GPS, per-storey maps) vs the default 2-D full"
storey_tables _gt_noisy \
  "${label} (300 episodes): storey-aware presets with gt_noisy, full vs frontier" \
  "${label} (300 episodes), gt_noisy: full with storeys (3-D GPS, per-storey maps) vs the 2-D full"
echo "${dest}: written (summary.md, compare.csv, compare.tex, paired.*, storeys.md, d0.md, <agent>/report/)"
