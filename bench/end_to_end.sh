#!/usr/bin/env bash
# The whole-process benchmark: `isomesh extract INPUT --iso V -o out.ply`
# against the VTK pipeline a user would write instead (bench/vtk_pipeline.py:
# the format's reader, vtkFlyingEdges3D with normals, vtkPLYWriter binary, run
# by Debian's /usr/bin/python3 with python3-vtk9), each as a process: wall
# time, CPU time (user + system), peak resident memory (GNU time's maximum
# RSS) and output bytes, medians of RUNS alternating runs, with ratios. Both
# use every core (TBB; VTK's SMP backend is TBB in Debian's build).
#
# Inputs: the MRI head of the data cache (NIfTI gz, uint8) and generated
# volumes on N^3 samples (bench_make_volumes: the head resampled, or
# turbulence) as uint8, int16 and float32, each as raw, NRRD and NIfTI;
# generated files are kept in WORK and reused. Also the start-up:
# `isomesh --help`, and `isomesh info` on a small (32^3) NIfTI file.
#
#   bench/end_to_end.sh [--sizes "256 768"] [--field head|turbulence] [--runs 5] [--work cache/bench]
#                       [--types "uint8 int16 float32"] [--formats "raw nrrd nii"]
# Prints a Markdown table (docs/figures.md keeps one with its command).
set -euo pipefail
cd "$(dirname "$0")/.."

sizes="256 768"
field=head
runs=5
work=cache/bench
types="uint8 int16 float32"
formats="raw nrrd nii"
while [[ $# -gt 0 ]]; do
  case $1 in
    --sizes) sizes=$2; shift 2 ;;
    --field) field=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --types) types=$2; shift 2 ;;
    --formats) formats=$2; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "end_to_end.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

isomesh=build/bin/isomesh
make_volumes=build/bench/bench_make_volumes
python=/usr/bin/python3
for tool in "$isomesh" "$make_volumes"; do
  [[ -x $tool ]] || { echo "end_to_end.sh: $tool is missing: run scripts/build.sh" >&2; exit 2; }
done
command -v /usr/bin/time >/dev/null || { echo "end_to_end.sh: GNU time is missing (apt-get install time)" >&2; exit 2; }
$python -c "import vtk" 2>/dev/null || { echo "end_to_end.sh: python3-vtk9 is missing (apt-get install python3-vtk9)" >&2; exit 2; }
mkdir -p "$work"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# One run of a command: "wall cpu peak_kb" on stdout; the command's own output is dropped.
measure() {
  /usr/bin/time -f "%e %U %S %M" -o "$scratch/time" "$@" >/dev/null 2>"$scratch/err" || {
    echo "end_to_end.sh: failed: $*" >&2
    cat "$scratch/err" >&2
    exit 1
  }
  awk '{ printf "%s %.2f %s\n", $1, $2 + $3, $4 }' "$scratch/time"
}

# Median of the numbers on stdin.
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# The inputs: "path type n iso" lines.
inputs=()
if [[ -f cache/data/ch2.nii.gz ]]; then inputs+=("cache/data/ch2.nii.gz uint8 181x217x181 49"); fi
# The volumes of one field and size, made once: their list file.
volumes() {
  local list=$work/$1_$2.txt
  if [[ ! -s $list ]]; then
    echo "# generating $1 $2^3 in $work" >&2
    "$make_volumes" "$work" "$2" "$1" >"$list.part"
    mv "$list.part" "$list"
  fi
  echo "$list"
}
small=$(awk '$2 == "uint8" && $1 ~ /\.nii$/ { print $1 }' "$(volumes "$field" 32)")
for n in $sizes; do
  list=$(volumes "$field" "$n")
  while read -r path type size iso; do
    ext=${path##*.}
    [[ " $types " == *" $type "* && " $formats " == *" $ext "* ]] && inputs+=("$path $type ${size}^3 $iso")
  done <"$list"
done

# Start-up.
for what in help info; do
  : >"$scratch/w"
  : >"$scratch/m"
  for ((r = 0; r < runs; ++r)); do
    if [[ $what == help ]]; then read -r w c m < <(measure "$isomesh" --help)
    else read -r w c m < <(measure "$isomesh" info "$small"); fi
    echo "$w" >>"$scratch/w"
    echo "$m" >>"$scratch/m"
  done
  echo "# isomesh $what$([[ $what == info ]] && echo " $(basename "$small")"): wall $(median <"$scratch/w") s, peak $(( $(median <"$scratch/m" | cut -d. -f1) / 1024 )) MB (median of $runs)"
done
read -r _ _ startup_kb < <(measure "$isomesh" --help)

echo
echo "| input | type | samples | isomesh wall s | CPU s | peak MB | out MB | VTK wall s | CPU s | peak MB | out MB | wall isomesh / VTK | peak isomesh / VTK | (peak − start-up) / (samples + mesh) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for entry in "${inputs[@]}"; do
  read -r path type size iso <<<"$entry"
  extra=()
  vtk_extra=()
  if [[ $path == *.raw ]]; then
    n=${size%^3}
    extra=(--raw-dims "$n,$n,$n" --raw-type "$type")
    vtk_extra=(--raw-dims "$n,$n,$n" --raw-type "$type")
  fi
  for f in iw ic im vw vc vm; do : >"$scratch/$f"; done
  for ((r = 0; r < runs; ++r)); do
    read -r w c m < <(measure "$isomesh" extract "$path" --iso "$iso" "${extra[@]}" -o "$scratch/isomesh.ply" --quiet)
    echo "$w" >>"$scratch/iw"; echo "$c" >>"$scratch/ic"; echo "$m" >>"$scratch/im"
    read -r w c m < <(measure "$python" bench/vtk_pipeline.py "$path" "$iso" "$scratch/vtk.ply" "${vtk_extra[@]}")
    echo "$w" >>"$scratch/vw"; echo "$c" >>"$scratch/vc"; echo "$m" >>"$scratch/vm"
  done
  ibytes=$(stat -c %s "$scratch/isomesh.ply")
  vbytes=$(stat -c %s "$scratch/vtk.ply")
  # The samples at their own type: the file less its header (exact for raw,
  # NRRD and NIfTI; for gz the product of the dims and the type size).
  case $type in uint8) b=1 ;; int16) b=2 ;; *) b=4 ;; esac
  samples=$(echo "${size%^3}" | awk -F'x' -v b="$b" '{ if (NF == 1) print $1 ^ 3 * b; else print $1 * $2 * $3 * b }')
  iw=$(median <"$scratch/iw"); ic=$(median <"$scratch/ic"); im=$(median <"$scratch/im")
  vw=$(median <"$scratch/vw"); vc=$(median <"$scratch/vc"); vm=$(median <"$scratch/vm")
  awk -v p="$(basename "$path")" -v t="$type" -v s="$size" -v iw="$iw" -v ic="$ic" -v im="$im" -v ib="$ibytes" \
      -v vw="$vw" -v vc="$vc" -v vm="$vm" -v vb="$vbytes" -v st="$startup_kb" -v need="$samples" 'BEGIN {
    printf "| %s | %s | %s | %.2f | %.2f | %.0f | %.1f | %.2f | %.2f | %.0f | %.1f | %.2f | %.2f | %.2f |\n",
      p, t, s, iw, ic, im / 1024, ib / 1e6, vw, vc, vm / 1024, vb / 1e6, iw / vw, im / vm, (im - st) * 1024 / (need + ib) }'
done
echo
echo "# medians of $runs alternating runs; peak = maximum resident set (GNU time); start-up peak $(( startup_kb / 1024 )) MB"
