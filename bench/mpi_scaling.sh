#!/usr/bin/env bash
# Scaling of extract under mpirun on this machine: strong scaling (one volume,
# np 1 and 2) and weak scaling (np 1 to 4, each rank with the same number of
# layers; beyond the cores the ranks are oversubscribed, and the table says
# so). The volumes are the MRI head resampled by bench_make_large_volume
# (written to WORK once, reused). Per rank, from --stats: its cell layers,
# bytes read, the halo (the two sample layers it reads beyond its own, which
# its neighbours read too), the bytes it sends its neighbours (the shared
# faces' vertex numbers, positions, edges and component labels), and the
# seconds reading, meshing, writing and waiting. Every run's output is compared with the single-process one.
#
#   bench/mpi_scaling.sh [--nxy 1024] [--layers 512] [--work cache/bench]
set -euo pipefail
cd "$(dirname "$0")/.."
nxy=1024
layers=512
work=cache/bench
while [[ $# -gt 0 ]]; do
  case $1 in
    --nxy) nxy=$2; shift 2 ;;
    --layers) layers=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "mpi_scaling.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
isomesh=build/bin/isomesh
make=build/bench/bench_make_large_volume
command -v mpirun >/dev/null || { echo "mpi_scaling.sh: mpirun is missing (apt-get install openmpi-bin)" >&2; exit 2; }
command -v jq >/dev/null || { echo "mpi_scaling.sh: jq is missing (apt-get install jq)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cores=$(nproc)
mkdir -p "$work"
out=$(mktemp -d "$work/scaling.XXXXXX")
trap 'rm -rf "$out"' EXIT

volume() {  # nz: the path of an nxy x nxy x nz head, made once
  local v=$work/head_${nxy}x${nxy}x$1_uint8.raw
  [[ -s $v && -s $v.txt ]] || "$make" "$v" "$nxy" "$nxy" "$1" >"$v.txt"
  echo "$v"
}

# One run: np, volume, nz -> a table line per run and one per rank.
run() {
  local np=$1 v=$2 nz=$3 kind=$4
  local iso
  read -r _ _ _ _ iso <"$v.txt"
  local args=(extract "$v" --raw-dims "$nxy,$nxy,$nz" --raw-type uint8 --iso "$iso" -q)
  [[ -s $out/one_$nz.ply ]] || "$isomesh" "${args[@]}" -o "$out/one_$nz.ply"
  local start end
  start=$(date +%s.%N)
  if [[ $np == 1 ]]; then "$isomesh" "${args[@]}" --memory-limit 64G -o "$out/r.ply" --stats "$out/r.json"
  else mpirun --oversubscribe -np "$np" "$isomesh" "${args[@]}" -o "$out/r.ply" --stats "$out/r.json"; fi
  end=$(date +%s.%N)
  cmp -s "$out/r.ply" "$out/one_$nz.ply" || { echo "mpi_scaling.sh: np $np output differs from the single process's" >&2; exit 1; }
  local note=""
  (( np > cores )) && note=" (oversubscribed: $np ranks on $cores cores)"
  printf "| %s | %d%s | %d | %.2f |" "$kind" "$np" "$note" "$nz" "$(echo "$end - $start" | bc)"
  if [[ $np == 1 ]]; then
    jq -r '"  \(.streamed.bytes_read / 1048576 | floor) MiB read, read \(.seconds.read * 100 | round / 100) s, mesh \(.seconds.mesh * 100 | round / 100) s, write \(.seconds.write * 100 | round / 100) s |"' "$out/r.json"
  else
    jq -r --argjson layer $((nxy * nxy)) '[.rank_figures[] | "rank \(.rank): layers \(.layers[0])..\(.layers[1]), \(.bytes_read / 1048576 | floor) MiB read (halo \(2 * $layer / 1048576 | floor) MiB), \(.bytes_sent / 1024 | floor) KiB sent, read \(.seconds.read * 100 | round / 100) s, mesh \(.seconds.mesh * 100 | round / 100) s, write \(.seconds.write * 100 | round / 100) s, wait \(.seconds.wait * 100 | round / 100) s"] | join("; ") + " |"' "$out/r.json"
  fi
}

echo "# $cores cores; the head at ${nxy} x ${nxy} x nz uint8; wall s is the whole process (mpirun included)"
echo
echo "| scaling | ranks | nz | wall s | per rank |"
echo "|---|---|---|---|---|"
strong=$(volume "$layers")
for np in 1 2; do run "$np" "$strong" "$layers" strong; done
for np in 1 2 3 4; do
  nz=$((layers / 2 * np))
  run "$np" "$(volume "$nz")" "$nz" weak
done
