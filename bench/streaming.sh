#!/usr/bin/env bash
# The large-volume benchmark of extract --memory-limit: a volume larger than
# the memory a run may use (default 2048 x 2048 x 1536 uint8, 6 GiB: the MRI
# head of the data cache resampled by bench_make_large_volume, written to
# WORK once and reused, never committed) meshed as a process three ways:
# streamed within --memory-limit LIMIT, in core (where it fits), and by the
# VTK pipeline a user would write (bench/vtk_pipeline.py: the raw reader,
# vtkFlyingEdges3D with normals, vtkPLYWriter), which must hold the whole
# volume and the whole mesh. Wall time, CPU time, peak resident memory (GNU
# time) and output bytes; the streamed and in-core outputs are compared byte
# for byte.
#
#   bench/streaming.sh [--dims 2048,2048,1536] [--limit 2G] [--work cache/bench] [--skip "vtk incore"]
set -euo pipefail
cd "$(dirname "$0")/.."

dims=2048,2048,1536
limit=2G
work=cache/bench
skip=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --dims) dims=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --skip) skip=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "streaming.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
isomesh=build/bin/isomesh
make=build/bench/bench_make_large_volume
for tool in "$isomesh" "$make"; do
  [[ -x $tool ]] || { echo "streaming.sh: $tool is missing: run scripts/build.sh" >&2; exit 2; }
done
command -v /usr/bin/time >/dev/null || { echo "streaming.sh: GNU time is missing (apt-get install time)" >&2; exit 2; }
mkdir -p "$work"
IFS=, read -r nx ny nz <<<"$dims"
volume=$work/head_${nx}x${ny}x${nz}_uint8.raw
meta=$volume.txt
if [[ ! -s $meta || ! -s $volume ]]; then
  echo "# generating $volume" >&2
  "$make" "$volume" "$nx" "$ny" "$nz" >"$meta"
fi
read -r _ _ _ _ iso <"$meta"
out=$(mktemp -d "$work/streaming.XXXXXX")
trap 'rm -rf "$out"' EXIT

run() {  # name, command...: one line of the table
  local name=$1
  shift
  /usr/bin/time -f "%e %U %S %M" -o "$out/time" "$@" >"$out/$name.log" 2>&1 || {
    echo "streaming.sh: $name failed:" >&2
    cat "$out/$name.log" >&2
    exit 1
  }
  read -r wall user sys peak <"$out/time"
  local bytes
  bytes=$(stat -c %s "$out/$name.ply")
  awk -v n="$name" -v w="$wall" -v c="$(echo "$user + $sys" | bc)" -v p="$peak" -v b="$bytes" \
    'BEGIN { printf "| %s | %.1f | %.1f | %.0f | %.0f |\n", n, w, c, p / 1024, b / 1048576 }'
}

echo "# $volume: $nx x $ny x $nz uint8 ($(( nx * ny * nz / 1048576 )) MiB), iso $iso, $(nproc) cores"
echo
echo "| run | wall s | CPU s | peak MiB | output MiB |"
echo "|---|---|---|---|---|"
raw=(--raw-dims "$dims" --raw-type uint8)
run streamed "$isomesh" extract "$volume" "${raw[@]}" --iso "$iso" --memory-limit "$limit" -o "$out/streamed.ply" --stats "$out/streamed.json"
[[ " $skip " == *" incore "* ]] || run incore "$isomesh" extract "$volume" "${raw[@]}" --iso "$iso" -o "$out/incore.ply" --quiet
[[ " $skip " == *" vtk "* ]] || run vtk /usr/bin/python3 bench/vtk_pipeline.py "$volume" "$iso" "$out/vtk.ply" "${raw[@]}"
echo
grep -E "^(streamed|triangles|vertices|seconds) " "$out/streamed.log" | sed 's/^/# /'
if [[ -f $out/incore.ply ]]; then
  if cmp -s "$out/streamed.ply" "$out/incore.ply"; then echo "# streamed and in-core outputs: the same bytes"
  else echo "# streamed and in-core outputs DIFFER"; exit 1; fi
fi
