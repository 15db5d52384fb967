#!/usr/bin/env bash
# Fails when a module includes a header of a module above it (docs/ARCHITECTURE.md,
# "Dependency direction"). Usage: check_module_deps.sh SOURCE_DIR
set -u
src="${1:?source dir}/src"
declare -A allowed=(
  [util]="util"
  [math]="util math"
  [shader]="util math shader"
  [raster]="util math shader raster"
  [gl]="util math shader raster gl"
  [scene]="util math shader raster scene"
  [io]="util math scene io"
  [app]="util math shader raster gl scene io app"
)
status=0
for module in "${!allowed[@]}"; do
  [ -d "$src/$module" ] || continue
  while IFS= read -r line; do
    file=${line%%:*}
    inc=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$line")
    [ -d "$src/$inc" ] || continue   # not a module (e.g. a local header)
    if [[ " ${allowed[$module]} " != *" $inc "* ]]; then
      echo "upward dependency: $file includes $inc/ (module $module may include: ${allowed[$module]})"
      status=1
    fi
  done < <(grep -rHE '^\s*#\s*include "[a-z_]+/' "$src/$module" || true)
done
[ $status -eq 0 ] && echo "module dependencies point downward"
exit $status
