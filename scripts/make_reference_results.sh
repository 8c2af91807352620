#!/usr/bin/env bash
# Regenerate the reference results under results/<split>/ (default: the mini_v1 and val_v1 splits):
# the default full agent (offline `prior` scorer) and the frontier / random baselines.
#
#   scripts/make_reference_results.sh            # both splits
#   scripts/make_reference_results.sh mini_v1    # one split
#
# Runs go to runs/reference-<split>-<sha>/ (resumable: rerun after an interruption); only the small
# files (config.yaml, episodes.jsonl, report tables) are copied into results/, not step files.
#
# The v1 tables keep the v1 perception, the semantic sensor through its noise model
# (agent.detector=gt_noisy), so that they stay comparable with every v1 figure; the learned
# RGB-D detector (every agent's default) is measured on v1 houses by
# `objnav-bench eval-detector --split val_v1` (docs/detector.md) and on v2 by
# scripts/make_reference_results_v2.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v objnav-bench > /dev/null || { echo "objnav-bench not found: pip install -e . (or activate the venv)" >&2; exit 2; }
splits=("$@")
[ ${#splits[@]} -eq 0 ] && splits=(mini_v1 val_v1)
for split in "${splits[@]}"; do
  # one runs dir per version of the split's episode file: resumable, never mixed after a refreeze
  sha=$(sha256sum "episodes/${split}.json.gz" | cut -c1-12)
  runs="runs/reference-${split}-${sha}"
  objnav-bench ablate --preset baselines --split "${split}" --out "${runs}" --no-progress \
    agent.detector=gt_noisy > /dev/null
  dest="results/${split}"
  mkdir -p "${dest}"
  for run in full frontier random; do
    mkdir -p "${dest}/${run}"
    cp "${runs}/${run}/config.yaml" "${runs}/${run}/episodes.jsonl" "${dest}/${run}/"
    objnav-bench report "${dest}/${run}" --out "${dest}/${run}/report" > /dev/null 2>&1
  done
  objnav-bench compare "${dest}/full" "${dest}/frontier" "${dest}/random" \
    --title "${split}: default full agent (offline prior scorer) vs baselines" \
    --out "${dest}" > /dev/null
  echo "${dest}: written (summary.md, compare.csv, compare.tex, <run>/report/)"
done
