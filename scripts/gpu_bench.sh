#!/usr/bin/env bash
# Times surface extraction on the GPU through headless EGL (no X server), against the CPU reference, on the
# printable masks of the 128³ and 300³ phantoms, and prints a table of medians (5 repetitions).
# Builds only what it needs into BUILD_DIR (default build-gpu-bench/). Runs anywhere EGL gives an OpenGL 4.3
# core context: on an NVIDIA machine it times the GPU; on a machine without one (Mesa's llvmpipe through the
# surfaceless platform) it still runs and says so. Extra arguments go to the benchmark binary.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-gpu-bench}
jobs=${JOBS:-$(nproc)}

missing=()
for tool in cmake c++ pkg-config; do command -v "$tool" >/dev/null || missing+=("$tool"); done
pkg-config --exists egl 2>/dev/null || missing+=("libegl-dev (pkg-config egl)")
[ -f /usr/include/GL/glcorearb.h ] || missing+=("GL/glcorearb.h (libgl-dev or mesa-common-dev)")
[ -f /usr/include/benchmark/benchmark.h ] || missing+=("libbenchmark-dev")
if [ ${#missing[@]} -gt 0 ]; then
  echo "gpu_bench: missing ${missing[*]} (scripts/setup.sh installs them)" >&2
  exit 1
fi

# NVIDIA's EGL vendor file where driver containers put it, when glvnd would not find it by itself.
nvidia_egl=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] && [ -f "$nvidia_egl" ] &&
   [ ! -e /usr/share/glvnd/egl_vendor.d/10_nvidia.json ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=$nvidia_egl
fi

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
echo "== building fetalprint_bench_gl into $build_dir (-j$jobs)"
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DFETALPRINT_BUILD_GL=ON \
  -DFETALPRINT_BUILD_APP=OFF -DFETALPRINT_BUILD_TESTS=OFF -DFETALPRINT_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build_dir" -j"$jobs" --target fetalprint_bench_gl >/dev/null

log=$(mktemp)
trap 'rm -f "$log"' EXIT
echo "== running (5 repetitions; generating the phantoms takes a while)"
"$build_dir"/bench/fetalprint_bench_gl --gl-context=egl --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true "$@" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }

renderer=$(sed -n 's/^GL context: //p' "$log" | head -n1)
echo
echo "machine:  $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "renderer: $renderer"
case "$renderer" in
  *llvmpipe* | *softpipe* | *swrast*) echo "note:     no GPU here: the 'GPU' column is Mesa's software rasteriser on the CPU" ;;
esac
echo
awk '
  /_median/ {
    split($1, name, "/"); size = name[2]; value = $2; unit = $3
    if (unit == "us") value /= 1000; else if (unit == "ns") value /= 1e6; else if (unit == "s") value *= 1000
    if (name[1] == "BM_CpuReference") cpu[size] = value; else gpu[size] = value
    for (i = 4; i <= NF; ++i) if ($i ~ /^triangles=/) { sub("triangles=", "", $i); tris[size] = $i }
    if (!(size in seen)) { seen[size] = 1; order[++n] = size }
  }
  END {
    printf "%-8s %12s %24s %10s %12s\n", "mask", "CPU ms", "GPU ms (incl. readback)", "speed-up", "triangles"
    for (k = 1; k <= n; ++k) {
      s = order[k]
      printf "%-8s %12.2f %24.2f %9.1fx %12s\n", s "^3", cpu[s], gpu[s], (gpu[s] > 0 ? cpu[s] / gpu[s] : 0), tris[s]
    }
  }' "$log"
