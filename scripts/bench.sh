#!/usr/bin/env bash
# The benchmark of issue #5 in one command: softgl (C++ API and GL API) against Mesa's
# llvmpipe (OSMesa) on the same scenes, 1 and 2 threads, every peer in its own process.
# Builds the release preset if needed, runs bench/bench_driver (and bench/micro_bench),
# prints the table and writes docs/PERFORMANCE.md with the machine it ran on.
#
# Usage: scripts/bench.sh [--quick] [--build-dir DIR] [--doc FILE] [--out DIR]
#   --quick      smoke run: the 75K bunny only, few frames; the document goes to OUT/
#                unless --doc is given (docs/PERFORMANCE.md keeps the full run)
#   --build-dir  build folder (default build/release, the release preset)
#   --doc        where to write the document (default docs/PERFORMANCE.md)
#   --out        images, results.csv and logs (default BUILD/bench/out)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

quick=0
build=""
doc=""
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --build-dir) build=$2; shift ;;
    --doc) doc=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "usage: scripts/bench.sh [--quick] [--build-dir DIR] [--doc FILE] [--out DIR]" >&2; exit 2 ;;
  esac
  shift
done

scripts/setup.sh
scripts/fetch_assets.sh
# Configure (also an existing folder: the benchmarks may be off there), then build only them.
if [ -z "$build" ]; then
  build=build/release
  cmake --preset release -DSOFTGL_BUILD_BENCH=ON >/dev/null
else
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSOFTGL_BUILD_BENCH=ON >/dev/null
fi
cmake --build "$build" --target bench_driver micro_bench
out=${out:-$build/bench/out}
if [ -z "$doc" ]; then
  if [ $quick -eq 1 ]; then doc=$out/PERFORMANCE.md; else doc=docs/PERFORMANCE.md; fi
fi
mkdir -p "$out"
rm -f "$out"/*.png

m=assets/meshes
# Frame counts per mesh: WARMUP FRAMES-PER-RUN RUNS (the median of RUNS is reported).
if [ $quick -eq 1 ]; then
  sizes=(--size 640x480)
  meshes=(--mesh bunny "$m/bunny00.off" 1 2 3)
  clear=(--clear 2 10 3)
  processes=1
  frames_desc="bunny 1 + 3 × 2, clear 2 + 3 × 10"
  micro_time=0.01
else
  sizes=(--size 1920x1080 --size 640x480)
  meshes=(--mesh bunny-npm "$m/bunny_npm.off" 3 20 3
          --mesh bunny "$m/bunny00.off" 2 8 3
          --mesh sphere-1M sphere 1 2 3)
  clear=(--clear 5 100 3)
  processes=3
  frames_desc="bunny-npm 3 + 3 × 20, bunny 2 + 3 × 8, sphere-1M 1 + 3 × 2, clear 5 + 3 × 100, in each of $processes processes per peer"
  micro_time=0.2
fi

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date +%s)
# The 1-minute load every 15 s while the benchmark runs (other work on the machine).
(while sleep 15; do cut -d' ' -f1 /proc/loadavg; done) > "$out/load.txt" &
sampler=$!
trap 'kill "$sampler" 2>/dev/null || true' EXIT
status=0
"$build/bench/bench_driver" --bin "$build/bench" --out "$out" --table "$out/table.md" \
  --threads 1,2 --processes $processes "${sizes[@]}" "${clear[@]}" "${meshes[@]}" || status=$?
export GLIBC_TUNABLES=glibc.malloc.trim_threshold=268435456
SOFTGL_THREADS=1 "$build/bench/micro_bench" --benchmark_min_time=$micro_time \
  > "$out/micro.txt" 2> "$out/micro.err" || status=$?
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
kill "$sampler" 2>/dev/null || true
load_during=$(awk '{ s += $1; if ($1 > m) m = $1 } END {
  if (NR) printf "mean %.1f, max %.1f over %d samples", s / NR, m, NR; else print "not sampled" }' \
  "$out/load.txt")
minutes=$(( ($(date +%s) - started + 59) / 60 ))

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
cores=$(nproc)
mem=$(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)
mesa=$(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || echo unknown)
cxx=$(c++ --version | head -n 1)
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$(git status --porcelain --untracked-files=no -- src 2>/dev/null | wc -l)
run_kind=$([ $quick -eq 1 ] && echo "quick run" || echo "full run")

{
  echo "# Performance: softgl against Mesa's llvmpipe (issue #5)"
  echo
  echo "Written by \`scripts/bench.sh\` ($run_kind) on $(date -u '+%Y-%m-%d %H:%M UTC'); rerun it"
  echo "rather than editing this file. It took $minutes min."
  echo
  echo "- Machine: $cpu, $cores cores ($(nproc --all) online), $mem; $(uname -sr)."
  echo "- Load average (1, 5, 15 min) before: $load_before; after: $load_after; 1-min load"
  echo "  during the run: $load_during (2 cores: above 2 the peers shared the CPUs)."
  echo "  **The machine is shared with other work and noisy**: compare numbers within one run"
  echo "  (the peers of a row ran back to back), not across runs."
  echo "- llvmpipe: Mesa $mesa (libosmesa6). Compiler: $cxx, release build (-O3 for shader, raster and gl, -O2 elsewhere)."
  echo "- softgl: commit $commit$([ "$dirty" -gt 0 ] && echo ", with $dirty uncommitted change(s) in src/")."
  echo
  echo "## What runs"
  echo
  echo "Scene (bench/bench_scene.c, shared by every peer): RGBA8, 24-bit depth, depth test on,"
  echo "culling off, colour and depth cleared every frame; perspective 45° vertical fov, near"
  echo "0.1, far 100; the mesh fitted into its bounding sphere, which touches the top and bottom"
  echo "of the view, tilted 15° about x and turning 0.5° per frame about y; a point light at eye"
  echo "space (1.5, 2, 0.5), intensity 11/d², ambient 0.15 × albedo, Blinn-Phong exponent 32."
  echo "One frame = clear, draw, glFinish (softgl's C++ API: the draw returns with the image in"
  echo "the caller's buffer), the image in the caller's buffer inside the frame time."
  echo
  echo "| mode | softgl C++ API (cpp_bench) | softgl GL API (gl_bench_softgl) | llvmpipe (gl_bench_mesa) |"
  echo "|---|---|---|---|"
  echo "| black | ConstantColorProgram | glDrawElements, constant glColor | same C program |"
  echo "| lambert | GouraudLambertProgram | fixed-function light, quadratic attenuation 1/11 | same |"
  echo "| phong | BlinnPhongProgram | – (no GLSL in softgl's GL) | GLSL 1.20, the same formula |"
  echo "| immediate | – (no immediate mode) | glBegin/glNormal/glVertex, lighting as lambert | same |"
  echo "| wire | ConstantColorProgram, lines | glDrawElements(GL_LINES) of the unique edges | same |"
  echo "| clear | clearColor + clearDepth | glClear + glFinish | same |"
  echo
  echo "Meshes: bunny-npm (npm \`bunny\` 1.0.1, 3,674 triangles, fill-bound), bunny (CGAL's"
  echo "closed bunny00.off, 75,408 triangles), sphere-1M (geodesic, each icosahedron face split"
  echo "224 × 224: 1,003,520 triangles, 501,762 shared vertices, generated). Every peer runs in its"
  echo "own process with GLIBC_TUNABLES=glibc.malloc.trim_threshold=268435456 and"
  echo "LP_NUM_THREADS = SOFTGL_THREADS = thr. Frames: after warm-up frames, RUNS runs of FRAMES"
  echo "frames each, and the median run's mean ms per frame; each peer runs in several processes"
  echo "per row, interleaved with the other peers' (A, B, C, A, B, C, ...), and the row reports"
  echo "the median process, so a slow spell of the shared machine hits every peer alike"
  echo "($frames_desc)."
  echo
  echo "Columns: **fps ratio** = llvmpipe ms / softgl ms (softgl's frames per second over"
  echo "llvmpipe's; above 1 softgl is faster). **Peak RSS** = VmHWM of each process (mesh data"
  echo "included, the same for every peer). **Differing px** = pixels of softgl's last frame that"
  echo "differ from llvmpipe's in any channel, and in brackets those more than 16 levels apart;"
  echo "the images and red-on-grey diff images are in the output folder (\`$out\`)."
  echo
  echo "## Results"
  echo
  cat "$out/table.md"
  echo
  echo "## Microbenchmarks (bench/micro_bench, 1 thread)"
  echo
  echo "Per stage on the sphere split 64 × 64 (81,920 triangles); bench/micro_bench.cpp says how"
  echo "each stage is isolated."
  echo
  echo '```'
  grep -E '^(BM_|Benchmark|---)' "$out/micro.txt" || true
  echo '```'
} > "$doc"

cat "$out/table.md"
echo
echo "bench: wrote $doc (images and results.csv in $out)"
exit $status
