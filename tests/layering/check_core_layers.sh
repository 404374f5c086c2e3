#!/usr/bin/env bash
# Fails when a core layer (pure geometry/perception/map/planning code, ARCHITECTURE.md "Libraries")
# includes DDS, generated IDL types, YAML/XML/JSON parsing or file I/O, or when a header
# anywhere outside tests includes CGAL or OMPL (they stay inside .cpp files).
# Usage: check_core_layers.sh REPO_ROOT [CORE_DIR ...]   (default core dirs below)
set -u
root=${1:?repo root}
shift
if [[ $# -gt 0 ]]; then
  core_dirs=("$@")
else
  core_dirs=(shared/common shared/geometry shared/perception shared/map shared/messages
             central_planner/core robot_agent/core)
fi
forbidden='#include *[<"](fastdds/|fastrtps/|fastcdr/|yaml-cpp/|tinyxml2|nlohmann/|fstream|filesystem|cstdio|stdio\.h)|PubSubTypes|#include *"(fleetmap/idl/|idl/|shared/dds/)|std::(if|of)stream|fopen\('
status=0
for dir in "${core_dirs[@]}"; do
  [[ -d "$root/$dir" ]] || continue
  hits=$(grep -rnE "$forbidden" "$root/$dir" --include='*.hpp' --include='*.cpp' --include='*.h' || true)
  if [[ -n "$hits" ]]; then
    echo "core layer '$dir' uses DDS, IDL, parsing or file I/O:"
    echo "$hits"
    status=1
  fi
done
if [[ $# -eq 0 ]]; then
  hdr=$(cd "$root" && grep -rlE '#include *<(CGAL|ompl)/' --include='*.hpp' --include='*.h' shared central_planner robot_agent tools 2>/dev/null || true)
  if [[ -n "$hdr" ]]; then
    echo "headers include CGAL or OMPL (keep them inside .cpp files): $hdr"
    status=1
  fi
fi
[[ $status -eq 0 ]] && echo "core layers clean"
exit $status
