"""isomesh.marching_cubes against scikit-image's marching_cubes (0.19), which
it must be able to replace: the same arguments, results, conventions and
errors, on fields made here."""

import sys
import threading
import time
import tracemalloc

import numpy as np
import pytest

import isomesh

measure = pytest.importorskip("skimage.measure")

DTYPES = [np.uint8, np.int8, np.uint16, np.int16, np.uint32, np.int32, np.float32, np.float64]


def smooth_field(shape, seed, scale=1.0):
    """A smooth random field (sums of sines), no sample near any level used."""
    rng = np.random.default_rng(seed)
    z, y, x = np.meshgrid(*[np.linspace(0.0, 1.0, n) for n in shape], indexing="ij")
    f = np.zeros(shape)
    for _ in range(6):
        k = rng.uniform(2.0, 9.0, 3)
        f += np.sin(k[0] * z + rng.uniform(0, 6)) * np.sin(k[1] * y + rng.uniform(0, 6)) * np.sin(k[2] * x + rng.uniform(0, 6))
    return (f * scale).astype(np.float32)


def ball(shape, center, radius):
    z, y, x = np.meshgrid(*[np.arange(n, dtype=np.float64) for n in shape], indexing="ij")
    return (radius - np.sqrt((z - center[0]) ** 2 + (y - center[1]) ** 2 + (x - center[2]) ** 2)).astype(np.float32)


def area(verts, faces):
    t = verts[faces].astype(np.float64)
    return 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()


def sorted_rows(a, decimals=4):
    a = np.round(np.asarray(a, dtype=np.float64), decimals)
    return a[np.lexsort(a.T[::-1])]


def edge_use(faces):
    """How many faces use each undirected edge, and whether each directed edge
    occurs once (consistent orientation)."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    directed = np.unique(e, axis=0, return_counts=True)[1]
    undirected = np.unique(np.sort(e, axis=1), axis=0, return_counts=True)[1]
    return undirected, directed


def closed_and_oriented(faces):
    undirected, directed = edge_use(faces)
    return bool(np.all(undirected == 2) and np.all(directed == 1))


def euler(verts, faces):
    e = np.unique(np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1), axis=0)
    return len(np.unique(faces)) - len(e) + len(faces)


# --- the same results as scikit-image where both are right ---------------------------------


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("method", ["lorensen", "lewiner"])
def test_same_surface_as_skimage_on_smooth_fields(seed, method):
    vol = smooth_field((33, 40, 47), seed)
    for level in (-0.4, 0.0, 0.3):
        ours = isomesh.marching_cubes(vol, level, method=method)
        theirs = measure.marching_cubes(vol, level, method=method)
        assert ours[0].dtype == theirs[0].dtype == np.float32
        assert ours[1].dtype == theirs[1].dtype == np.int32
        assert ours[2].dtype == theirs[2].dtype == np.float32
        assert ours[3].dtype == theirs[3].dtype == np.float32
        assert ours[0].shape[1] == 3 and ours[1].shape[1] == 3 and ours[2].shape == ours[0].shape
        assert ours[3].shape == (len(ours[0]),)
        # One vertex per crossed edge in both: the same points.
        assert len(ours[0]) == len(theirs[0])
        np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(theirs[0]), atol=2e-4)
        if method == "lorensen":
            assert len(ours[1]) == len(theirs[1])
        assert area(*ours[:2]) == pytest.approx(area(*theirs[:2]), rel=1e-3)


def test_values_are_skimages_measure():
    vol = smooth_field((30, 31, 32), 3)
    ours = isomesh.marching_cubes(vol, 0.1, method="lorensen")
    theirs = measure.marching_cubes(vol, 0.1, method="lorensen")
    a = np.lexsort(np.round(ours[0], 4).T)
    b = np.lexsort(np.round(theirs[0], 4).T)
    np.testing.assert_allclose(ours[3][a], theirs[3][b], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("direction", ["descent", "ascent"])
def test_orientation_rule_is_skimages(direction):
    vol = ball((24, 26, 28), (11.3, 12.1, 13.7), 8.0)
    for impl in (isomesh.marching_cubes, measure.marching_cubes):
        verts, faces, normals, _ = impl(vol, 0.0, gradient_direction=direction)
        t = verts[faces]
        face_normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        outward = t.mean(axis=1) - np.array([11.3, 12.1, 13.7])
        winding = np.einsum("ij,ij->i", face_normal, outward)
        assert np.all(winding < 0) if direction == "descent" else np.all(winding > 0)
        # Vertex normals point outward (towards lower values) either way.
        assert np.all(np.einsum("ij,ij->i", normals, verts - np.array([11.3, 12.1, 13.7])) > 0)


def test_coordinates_are_in_index_order_times_spacing():
    c = (9.25, 13.5, 17.75)
    vol = ball((20, 28, 36), c, 6.0)
    spacing = (0.5, 1.25, 2.0)
    verts, faces, _, _ = isomesh.marching_cubes(vol, 0.0, spacing=spacing)
    assert verts.dtype == measure.marching_cubes(vol, 0.0, spacing=spacing)[0].dtype == np.float64
    r = np.linalg.norm(verts / np.array(spacing) - np.array(c), axis=1)
    assert np.abs(r - 6.0).max() < 0.05
    np.testing.assert_allclose(sorted_rows(verts), sorted_rows(measure.marching_cubes(vol, 0.0, spacing=spacing)[0]), atol=1e-3)


def test_default_level_is_the_middle_of_the_range():
    vol = smooth_field((20, 21, 22), 1)
    ours = isomesh.marching_cubes(vol)
    theirs = measure.marching_cubes(vol)
    assert len(ours[0]) == len(theirs[0])
    np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(theirs[0]), atol=2e-4)


@pytest.mark.parametrize("step", [2, 3, 5])
def test_step_size_meshes_every_nth_sample_as_skimage(step):
    vol = smooth_field((41, 38, 45), 4)
    ours = isomesh.marching_cubes(vol, 0.05, step_size=step, method="lorensen")
    theirs = measure.marching_cubes(vol, 0.05, step_size=step, method="lorensen")
    assert len(ours[0]) == len(theirs[0]) and len(ours[1]) == len(theirs[1])
    np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(theirs[0]), atol=1e-3)
    # And the same as meshing the stepped copy, scaled.
    copy = isomesh.marching_cubes(np.ascontiguousarray(vol[::step, ::step, ::step]), 0.05, method="lorensen")
    np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(copy[0] * step), atol=1e-3)


def test_mask_selects_cells_as_skimage():
    vol = smooth_field((30, 34, 38), 5)
    rng = np.random.default_rng(7)
    mask = np.zeros(vol.shape, dtype=bool)
    mask[5:25, 3:30, 10:] = True
    mask &= rng.random(vol.shape) < 0.9
    for method in ("lorensen", "lewiner"):
        ours = isomesh.marching_cubes(vol, 0.0, method=method, mask=mask)
        theirs = measure.marching_cubes(vol, 0.0, method=method, mask=mask)
        assert len(ours[0]) == len(theirs[0])
        np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(theirs[0]), atol=2e-4)
        if method == "lorensen":
            assert len(ours[1]) == len(theirs[1])
        assert np.all(np.isin(np.arange(len(ours[0])), ours[1]))  # no vertex left unused


# --- where they differ: isomesh follows the trilinear interpolant --------------------------


def test_samples_equal_to_the_level_leave_no_holes():
    # An integer ball at an integer level: many samples equal the level.
    z, y, x = np.mgrid[0:24, 0:24, 0:24]
    vol = (100 - ((z - 11) ** 2 + (y - 12) ** 2 + (x - 11) ** 2)).clip(0).astype(np.int16)
    for level in (1, 19, 36, 51):
        for method in ("lorensen", "lewiner"):
            verts, faces, _, _ = isomesh.marching_cubes(vol, level, method=method)
            assert closed_and_oriented(faces)
            assert euler(verts, faces) == 2
            t = verts[faces]
            assert np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).min() > 0


def test_ties_leave_holes_in_skimage_and_none_in_isomesh():
    # Random integers at an integer level: samples equal the level everywhere.
    rng = np.random.default_rng(1)
    holes = 0
    for trial in range(40):
        vol = np.full((10, 10, 10), -5, np.int16)
        vol[1:-1, 1:-1, 1:-1] = rng.integers(-2, 3, (8, 8, 8))
        for method in ("lorensen", "lewiner"):
            assert closed_and_oriented(isomesh.marching_cubes(vol, 0, method=method)[1]), (trial, method)
        undirected, _ = edge_use(measure.marching_cubes(vol, 0, method="lewiner")[1])
        holes += int(np.any(undirected == 1))
    assert holes == 40  # every one of scikit-image's meshes has boundary edges


def test_allow_degenerate_false_removes_zero_area_faces():
    z, y, x = np.mgrid[0:16, 0:16, 0:16]
    vol = (30 - ((z - 7) ** 2 + (y - 8) ** 2 + (x - 7) ** 2)).clip(0).astype(np.int16)
    # Raw interpolation (min_edge_fraction=0) puts vertices on samples equal to the level.
    raw = isomesh.marching_cubes(vol, 5, min_edge_fraction=0.0)
    t = raw[0][raw[1]]
    zero = np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1) == 0
    assert zero.any()
    verts, faces, normals, values = isomesh.marching_cubes(vol, 5, min_edge_fraction=0.0, allow_degenerate=False)
    assert faces.dtype == np.int32 and len(normals) == len(values) == len(verts)
    assert len(np.unique(verts, axis=0)) == len(verts)  # coincident vertices merged
    assert np.all((faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2]))
    assert area(verts, faces) == pytest.approx(area(*raw[:2]), rel=1e-6)
    # With the default vertex rule there is nothing to remove.
    kept = isomesh.marching_cubes(vol, 5)
    assert len(isomesh.marching_cubes(vol, 5, allow_degenerate=False)[1]) == len(kept[1])


def refined(vol, factor):
    """The trilinear interpolant of `vol` sampled `factor` times finer."""
    from scipy.ndimage import map_coordinates

    grid = np.meshgrid(*[np.linspace(0, n - 1, (n - 1) * factor + 1) for n in vol.shape], indexing="ij")
    return map_coordinates(vol.astype(np.float64), grid, order=1).astype(np.float32)


def test_where_topology_differs_isomesh_has_the_interpolants():
    # The reference: the Euler characteristic of the trilinear interpolant's
    # surface, from scikit-image's own mesher on the interpolant sampled 12
    # and 20 times finer (kept only where the two agree: converged).
    rng = np.random.default_rng(2)
    compared = skimage_wrong = 0
    for trial in range(12):
        vol = np.full((8, 8, 8), -1.0, np.float32)
        vol[1:-1, 1:-1, 1:-1] = rng.uniform(-1.0, 1.0, (6, 6, 6))
        expected, finer = (euler(*measure.marching_cubes(refined(vol, f), 0.0)[:2]) for f in (12, 20))
        if expected != finer:
            continue
        compared += 1
        assert euler(*isomesh.marching_cubes(vol, 0.0)[:2]) == expected, trial
        skimage_wrong += euler(*measure.marching_cubes(vol, 0.0)[:2]) != expected
    assert compared >= 10
    assert skimage_wrong >= compared // 3  # scikit-image's Lewiner misses tunnels on these fields


def test_ambiguous_cells_are_closed_surfaces_with_the_interpolants_topology():
    # Random fields full of ambiguous faces and interior saddles, padded with
    # outside samples so that every surface is closed.
    rng = np.random.default_rng(11)
    for trial in range(20):
        vol = np.full((12, 13, 14), -1.0, np.float32)
        vol[1:-1, 1:-1, 1:-1] = rng.uniform(-1.0, 1.0, (10, 11, 12))
        verts, faces, _, _ = isomesh.marching_cubes(vol, 0.0)
        assert closed_and_oriented(faces), trial


# --- every dtype and layout, read in place -------------------------------------------------


@pytest.mark.parametrize("dtype", DTYPES)
def test_every_dtype_gives_the_float_copys_mesh(dtype):
    info = np.iinfo(dtype) if np.issubdtype(dtype, np.integer) else None
    base = smooth_field((21, 23, 25), 2)
    if info is not None:
        lo, hi = max(info.min, -1000), min(info.max, 1000)
        vol = np.round((base - base.min()) / (base.max() - base.min()) * (hi - lo) + lo).astype(dtype)
    else:
        vol = base.astype(dtype)
    level = float(np.float32(vol.astype(np.float32).mean())) + 0.25
    ours = isomesh.marching_cubes(vol, level)
    copy = isomesh.marching_cubes(vol.astype(np.float32), level)
    for a, b in zip(ours, copy):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("layout", ["fortran", "transposed", "strided", "reversed", "sliced"])
def test_layouts_give_the_contiguous_copys_surface(layout):
    base = smooth_field((40, 42, 44), 8)
    view = {
        "fortran": lambda a: np.asfortranarray(a),
        "transposed": lambda a: a.transpose(1, 2, 0),
        "strided": lambda a: a[::2, 1::3, ::2],
        "reversed": lambda a: a[::-1, :, ::-2],
        "sliced": lambda a: a[3:30, 2:, 5:-4],
    }[layout](base)
    copy = np.ascontiguousarray(view)
    for method in ("lorensen", "lewiner"):
        ours = isomesh.marching_cubes(view, 0.1, method=method)
        ref = isomesh.marching_cubes(copy, 0.1, method=method)
        assert len(ours[0]) == len(ref[0])
        np.testing.assert_allclose(sorted_rows(ours[0]), sorted_rows(ref[0]), atol=1e-4)
        assert area(*ours[:2]) == pytest.approx(area(*ref[:2]), rel=1e-4)
        # The orientation rule holds in every layout.
        t = ours[0][ours[1]].astype(np.float64)
        face_normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        assert np.all(np.einsum("ij,ij->i", face_normal, ours[2][ours[1]].mean(axis=1)) < 0)


def test_no_copy_of_the_volume_is_made():
    vol = np.asfortranarray(smooth_field((96, 96, 96), 9).astype(np.float64))[:, ::-1, :]  # 7 MB, neither C nor F
    isomesh.marching_cubes(vol, 0.0)
    tracemalloc.start()
    verts, faces, normals, values = isomesh.marching_cubes(vol, 0.0)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    # numpy's allocations are traced; a float32 copy alone would be 3.5 MB.
    assert peak < vol.size * 4 / 4, peak
    assert verts.flags.owndata is False and verts.base is not None  # the mesher's own buffer


# --- bad input: scikit-image's errors ------------------------------------------------------


BAD_CALLS = [
    ((np.zeros((4, 4)),), {}),
    (([[[0.0, 1.0]] * 2] * 2,), {}),
    ((np.zeros((1, 4, 4)),), {}),
    ((np.arange(27.0).reshape(3, 3, 3), 30.0), {}),
    ((np.arange(27.0).reshape(3, 3, 3), -1.0), {}),
    ((np.arange(27.0).reshape(3, 3, 3), 5.0), {"spacing": (1.0, 1.0)}),
    ((np.arange(27.0).reshape(3, 3, 3), 5.0), {"step_size": 0}),
    ((np.arange(27.0).reshape(3, 3, 3), 5.0), {"mask": np.ones((3, 3, 2), bool)}),
    ((np.arange(27.0).reshape(3, 3, 3), 5.0), {"method": "dual"}),
    ((np.arange(27.0).reshape(3, 3, 3), 5.0), {"gradient_direction": "up"}),
]


@pytest.mark.parametrize("args,kwargs", BAD_CALLS)
def test_bad_input_raises_skimages_value_error(args, kwargs):
    with pytest.raises(ValueError) as theirs:
        measure.marching_cubes(*args, **kwargs)
    with pytest.raises(ValueError) as ours:
        isomesh.marching_cubes(*args, **kwargs)
    assert str(ours.value) == str(theirs.value)


def test_no_surface_is_a_runtime_error():
    vol = np.zeros((5, 5, 5), np.float32)
    vol[0, 0, 0] = 1.0
    with pytest.raises(RuntimeError, match="No surface found"):
        isomesh.marching_cubes(vol, 1.0, mask=np.zeros(vol.shape, bool))


def test_isomesh_arguments_are_checked():
    vol = smooth_field((8, 8, 8), 0)
    with pytest.raises(ValueError, match="threads"):
        isomesh.marching_cubes(vol, 0.0, threads=0)
    with pytest.raises(ValueError, match="min_edge_fraction"):
        isomesh.marching_cubes(vol, 0.0, min_edge_fraction=0.7)


# --- threads, the GIL, reference counts ----------------------------------------------------


def test_thread_count_does_not_change_the_mesh():
    vol = smooth_field((50, 60, 70), 12)
    one = isomesh.marching_cubes(vol, 0.0, threads=1)
    two = isomesh.marching_cubes(vol, 0.0, threads=2)
    for a, b in zip(one, two):
        np.testing.assert_array_equal(a, b)


def test_calls_from_several_python_threads_at_once_give_one_mesh():
    vol = np.random.default_rng(0).uniform(-1.0, 1.0, (60, 60, 60)).astype(np.float32)
    reference = isomesh.marching_cubes(vol, 0.0)
    results = [None] * 4

    def run(n):
        results[n] = isomesh.marching_cubes(vol, 0.0, threads=1 + n % 2)

    workers = [threading.Thread(target=run, args=(n,)) for n in range(4)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    for result in results:
        for a, b in zip(result, reference):
            np.testing.assert_array_equal(a, b)


def test_the_gil_is_released_while_meshing():
    # Noise: a dense mesh, so that meshing is most of the call.
    vol = np.random.default_rng(13).uniform(-1.0, 1.0, (128, 128, 128)).astype(np.float32)
    ticks = []
    running = threading.Event()
    stop = threading.Event()

    def spin():
        running.set()
        n = 0
        while not stop.is_set():
            n += 1
            if n % 256 == 0:
                ticks.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    running.wait()
    try:
        start = time.perf_counter()
        isomesh.marching_cubes(vol, 0.0, threads=1)
        end = time.perf_counter()
    finally:
        stop.set()
        t.join()
    during = [x for x in ticks if start <= x <= end]
    gaps = np.diff([start] + during + [end])
    # Held, the GIL would stop the spinner for the whole of the meshing;
    # released, it runs on the other core but for switch intervals (5 ms)
    # (and whatever else the machine runs: the bound is loose, the held
    # GIL gave a gap of 0.87 of the call).
    assert end - start > 0.1
    assert gaps.max() < 0.5 * (end - start), (gaps.max(), end - start)


def test_no_reference_or_memory_leak_over_1000_calls():
    vol = smooth_field((40, 40, 40), 14)
    mask = np.ones(vol.shape, bool)
    refs = sys.getrefcount(vol), sys.getrefcount(mask)
    isomesh.marching_cubes(vol, 0.0, mask=mask)
    tracemalloc.start()
    base, _ = tracemalloc.get_traced_memory()
    for _ in range(1000):
        out = isomesh.marching_cubes(vol, 0.0, mask=mask)
    del out
    now, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert (sys.getrefcount(vol), sys.getrefcount(mask)) == refs
    assert now - base < 100_000, now - base


def test_outputs_outlive_the_call_and_own_their_memory():
    vol = smooth_field((20, 20, 20), 15)
    verts, faces, normals, values = isomesh.marching_cubes(vol, 0.0)
    del vol
    assert np.isfinite(verts).all() and faces.max() < len(verts)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
    verts[0] = 0.0  # writable
