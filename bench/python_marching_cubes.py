#!/usr/bin/python3
"""isomesh.marching_cubes against skimage.measure.marching_cubes, in one
Python process, on the same arrays: wall time of each call (medians of RUNS
interleaved runs), for scikit-image's two methods and isomesh's at one thread
and at all cores, with the ratio at one thread. Prints a Markdown table
(docs/figures.md keeps one with its command).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_marching_cubes.py [--runs 7] [--work cache/bench]

Inputs: the MRI head resampled to 256^3 (bench_make_volumes, as for
bench/end_to_end.sh: uint8 and float32 NRRD in WORK) at its Otsu threshold,
and two built-in scenes sampled to about 256^3 float32 (gyroid, cloud).
"""

import argparse
import os
import statistics
import time
from pathlib import Path

import numpy as np
import skimage
import skimage.measure

import isomesh


def volumes(work):
    head = {"uint8": (work / "head_256_uint8.nrrd", 49.0), "float32": (work / "head_256_float32.nrrd", 49.1132812)}
    for dtype, (path, level) in head.items():
        if not path.exists():
            raise SystemExit(f"{path}: missing; make it with build/bench/bench_make_volumes (see bench/end_to_end.sh)")
        yield f"MRI head 256³ ({dtype})", np.ascontiguousarray(isomesh.read_volume(path).samples), level
    for name in ("gyroid", "cloud"):
        s = isomesh.scene(name)
        yield f"{name} {255}³ field (float32)", s.sample(resolution=253), s.iso


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--work", type=Path, default=Path("cache/bench"))
    args = parser.parse_args()
    cores = os.cpu_count()
    print(f"scikit-image {skimage.__version__}, numpy {np.__version__}, {cores} cores, medians of {args.runs} interleaved runs\n")
    print("| volume | shape | triangles (skimage lewiner / isomesh mc33) | skimage lewiner ms | isomesh mc33 1 thread ms "
          f"| ratio | isomesh mc33 {cores} threads ms | skimage lorensen ms | isomesh mc 1 thread ms | ratio "
          f"| isomesh mc {cores} threads ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, vol, level in volumes(args.work):
        calls = {
            "sk_lewiner": lambda: skimage.measure.marching_cubes(vol, level, method="lewiner"),
            "sk_lorensen": lambda: skimage.measure.marching_cubes(vol, level, method="lorensen"),
            "mc33_1": lambda: isomesh.marching_cubes(vol, level, method="lewiner", threads=1),
            "mc33_n": lambda: isomesh.marching_cubes(vol, level, method="lewiner"),
            "mc_1": lambda: isomesh.marching_cubes(vol, level, method="lorensen", threads=1),
            "mc_n": lambda: isomesh.marching_cubes(vol, level, method="lorensen"),
        }
        times = {k: [] for k in calls}
        faces = {}
        for _ in range(args.runs):
            for k, call in calls.items():
                start = time.perf_counter()
                out = call()
                times[k].append(1000.0 * (time.perf_counter() - start))
                faces[k] = len(out[1])
                del out
        ms = {k: statistics.median(v) for k, v in times.items()}
        print(f"| {label} | {'×'.join(map(str, vol.shape))} | {faces['sk_lewiner']:,} / {faces['mc33_1']:,} "
              f"| {ms['sk_lewiner']:.0f} | {ms['mc33_1']:.1f} | {ms['mc33_1'] / ms['sk_lewiner']:.3f} | {ms['mc33_n']:.1f} "
              f"| {ms['sk_lorensen']:.0f} | {ms['mc_1']:.1f} | {ms['mc_1'] / ms['sk_lorensen']:.3f} | {ms['mc_n']:.1f} |")


if __name__ == "__main__":
    main()
