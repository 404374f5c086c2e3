#!/usr/bin/env bash
# Perception benchmark: replays every shipped Radish log through `fleetmap scan` (line fitting on
# one core, partial-Hausdorff matching of consecutive scans with the initial guess perturbed by
# up to 0.2 m and 5 degrees) and prints one table row per log from its scan_metrics.json.
# Usage: bench/perception.sh [BUILD_DIR] [OUT_DIR]     (defaults: build/release, out/bench)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-out/bench}
bin="$build/tools/fleetmap/fleetmap"
[[ -x "$bin" ]] || { echo "bench: $bin not found; build first (cmake --build --preset release)" >&2; exit 2; }

# Reads one number from a flat or one-level-nested key of scan_metrics.json (no jq needed).
field() {  # field FILE KEY [SUBKEY]
  local file=$1 key=$2 sub=${3:-}
  if [[ -z "$sub" ]]; then
    sed -n "s/^  \"$key\": \([-0-9.e+]*\),\{0,1\}$/\1/p" "$file"
  else
    sed -n "/^  \"$key\": {/,/^  }/s/^    \"$sub\": \([-0-9.e+]*\),\{0,1\}$/\1/p" "$file"
  fi
}

printf '| log | scans | lines/scan | RMS residual m | match err m median | p90 | rot err rad median | match ms median | p90 | fit scans/s |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
for log in tests/data/laser/*.log.gz; do
  name=$(basename "$log" .log.gz)
  "$bin" --log-level warn scan --log "$log" --out "$out/$name" >/dev/null
  m="$out/$name/scan_metrics.json"
  printf '| %s | %s | %.2f | %.4f | %.4f | %.4f | %.4f | %.3f | %.3f | %.0f |\n' "$name" \
    "$(field "$m" scans)" "$(field "$m" lines_per_scan)" "$(field "$m" rms_residual_m)" \
    "$(field "$m" match_error_m median)" "$(field "$m" match_error_m p90)" \
    "$(field "$m" match_error_rad median)" "$(field "$m" match_ms median)" \
    "$(field "$m" match_ms p90)" "$(field "$m" fit_scans_per_s)"
done
