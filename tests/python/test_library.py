"""The library in Python (read_volume, extract, Mesh, scene, render) against
the isomesh command run on the same input: the same bytes, figures, pixels
and messages."""

import json
import os
import struct
import subprocess
import zlib
from pathlib import Path

import numpy as np
import pytest

import isomesh

BUILD = Path(os.environ.get("ISOMESH_BUILD_DIR", Path(__file__).resolve().parents[2] / "build"))
DATA = Path(os.environ.get("ISOMESH_DATA_DIR", Path(__file__).resolve().parents[2] / "cache" / "data"))
COMMAND = BUILD / "bin" / "isomesh"


def run(*args):
    return subprocess.run([str(COMMAND), *map(str, args)], capture_output=True, text=True)


def write_nrrd(path, samples, spacing=(0.5, 0.75, 1.25), origin=(-3.0, 2.0, 1.0)):
    """A raw NRRD of samples[k, j, i] (x fastest)."""
    types = {np.dtype(np.uint8): "uint8", np.dtype(np.int16): "int16", np.dtype(np.float32): "float"}
    nz, ny, nx = samples.shape
    header = (
        "NRRD0004\n"
        f"type: {types[samples.dtype]}\ndimension: 3\nsizes: {nx} {ny} {nz}\n"
        "space: left-posterior-superior\n"
        f"space directions: ({spacing[0]},0,0) (0,{spacing[1]},0) (0,0,{spacing[2]})\n"
        f"space origin: ({origin[0]},{origin[1]},{origin[2]})\n"
        "encoding: raw\nendian: little\n\n"
    )
    path.write_bytes(header.encode() + np.ascontiguousarray(samples).astype(samples.dtype.newbyteorder("<")).tobytes())


def blob(shape=(30, 34, 38), seed=3):
    rng = np.random.default_rng(seed)
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in shape], indexing="ij")
    f = 1.0 - np.sqrt(x**2 + (1.3 * y) ** 2 + (0.8 * z) ** 2) + 0.1 * np.sin(7 * x + rng.uniform()) * np.cos(5 * y)
    return np.round(np.clip(f, 0, 1) * 200).astype(np.int16)


def read_png(path):
    """8-bit RGBA PNG pixels (what the command's writer makes), rows top first."""
    data = Path(path).read_bytes()
    pos, chunks, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 6)
        elif kind == b"IDAT":
            chunks += body
        pos += 12 + length
    raw = zlib.decompress(chunks)
    stride = 4 * width
    out = np.zeros((height, stride), np.int32)
    previous = np.zeros(stride, np.int32)
    for r in range(height):
        f = raw[r * (stride + 1)]
        line = np.frombuffer(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)], np.uint8).astype(np.int32)
        cur = np.zeros(stride, np.int32)
        for i in range(stride):
            a = cur[i - 4] if i >= 4 else 0
            b = previous[i]
            c = previous[i - 4] if i >= 4 else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[i] = (line[i] + p) & 255
        out[r] = cur
        previous = cur
    return out.reshape(height, width, 4).astype(np.uint8)


@pytest.fixture
def nrrd(tmp_path):
    path = tmp_path / "blob.nrrd"
    write_nrrd(path, blob())
    return path


def test_read_volume_gives_the_stored_samples_in_place(nrrd):
    v = isomesh.read_volume(nrrd)
    assert v.samples.dtype == np.int16 and v.samples.shape == (30, 34, 38)
    np.testing.assert_array_equal(v.samples, blob())
    assert v.dims == (38, 34, 30)
    # The file's space is LPS: the volume comes in RAS+, x and y negated.
    assert v.file_frame == "LPS" and v.frame == "RAS"
    assert v.spacing == (0.5, 0.75, 1.25) and v.origin == (3.0, -2.0, 1.0)
    np.testing.assert_array_equal(v.axes, np.diag([-1.0, -1.0, 1.0]))
    lps = isomesh.read_volume(nrrd, frame="lps")
    assert lps.frame == "LPS" and lps.origin == (-3.0, 2.0, 1.0)
    np.testing.assert_array_equal(lps.axes, np.eye(3))
    index = isomesh.read_volume(nrrd, frame="index")
    assert index.frame == "index" and index.origin == (0.0, 0.0, 0.0) and index.spacing == (1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="frame"):
        isomesh.read_volume(nrrd, frame="xyz")
    assert v.format == "NRRD" and v.sample_type == "int16"
    assert v.value_range == (float(blob().min()), float(blob().max()))
    # The array is the volume's own memory: writing to it changes what is meshed.
    before = isomesh.extract(v, 100).triangle_count
    v.samples[:] = 0
    assert isomesh.extract(v, 100).triangle_count == 0 < before


@pytest.mark.parametrize("fmt", ["ply", "obj", "stl", "off", "vtp"])
@pytest.mark.parametrize("method", ["mc", "mc33"])
def test_read_extract_write_equals_the_commands_file(nrrd, tmp_path, fmt, method):
    ours = tmp_path / f"ours.{fmt}"
    theirs = tmp_path / f"theirs.{fmt}"
    isomesh.extract(isomesh.read_volume(nrrd), 100.5, method=method).write(ours)
    r = run("extract", nrrd, "--iso", "100.5", "--method", method, "-o", theirs, "--quiet")
    assert r.returncode == 0, r.stderr
    assert ours.read_bytes() == theirs.read_bytes()


@pytest.mark.parametrize("fmt", ["ply", "stl", "vtp"])
def test_ascii_matches_the_command(nrrd, tmp_path, fmt):
    ours, theirs = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    isomesh.extract(str(nrrd), 60).write(ours, ascii=True)
    assert run("extract", nrrd, "--iso", "60", "--ascii", "-o", theirs, "--quiet").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()


def test_format_names_the_encoding_whatever_the_extension(nrrd, tmp_path):
    mesh = isomesh.extract(str(nrrd), 60)
    mesh.write(tmp_path / "a.ply")
    mesh.write(tmp_path / "mesh.data", format="ply")
    assert (tmp_path / "mesh.data").read_bytes() == (tmp_path / "a.ply").read_bytes()
    mesh.write(tmp_path / "bare.ply", normals=False)
    assert b"property float nx" not in (tmp_path / "bare.ply").read_bytes()[:400]
    assert b"property float nx" in (tmp_path / "a.ply").read_bytes()[:400]


@pytest.mark.parametrize("source", ["volume", "path", "scene"])
def test_the_default_threshold_is_the_commands(nrrd, tmp_path, source):
    arg = {"volume": nrrd, "path": nrrd, "scene": "marschner-lobb"}[source]
    ours, theirs = tmp_path / "a.ply", tmp_path / "b.ply"
    given = isomesh.read_volume(nrrd) if source == "volume" else str(arg)
    isomesh.extract(given, resolution=40).write(ours)
    assert run("extract", arg, "-r", "40", "-o", theirs, "--quiet").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    if source == "volume":  # Otsu's threshold, the one `isomesh info` suggests
        stats = tmp_path / "info.json"
        assert run("info", nrrd, "--stats", stats).returncode == 0
        otsu = [s["value"] for s in json.loads(stats.read_text())["suggested_thresholds"] if s["name"] == "otsu"][0]
        lo, hi = given.value_range
        assert otsu != 0.5 * (lo + hi)
        assert isomesh.extract(given).vertices.tolist() == isomesh.extract(given, otsu).vertices.tolist()


def test_the_scan_round_trip_equals_the_command(tmp_path):
    head = DATA / "ch2.nii.gz"
    if not head.exists():
        pytest.skip("the test scans are not fetched (scripts/fetch_data.sh)")
    v = isomesh.read_volume(head)
    assert v.samples.dtype == np.uint8 and v.samples.shape == (181, 217, 181)
    ours, theirs = tmp_path / "ours.ply", tmp_path / "theirs.ply"
    isomesh.extract(v, 49.1).write(ours)
    assert run("extract", head, "--iso", "49.1", "-o", theirs, "--quiet").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()


def test_measure_gives_the_commands_figures(tmp_path):
    stats = tmp_path / "s.json"
    assert run("extract", "torus", "-r", "64", "--method", "mc33", "-o", tmp_path / "t.ply", "--stats", stats, "--quiet").returncode == 0
    cli = json.loads(stats.read_text())
    ours = isomesh.extract("torus", resolution=64, method="mc33").measure()
    assert ours["triangles"] == cli["triangles"] and ours["vertices"] == cli["vertices"]
    assert ours["euler"] == cli["euler"] == 0
    assert ours["area"] == pytest.approx(cli["area"], rel=1e-12)
    assert ours["closed"] and ours["manifold"] and ours["oriented"]
    assert ours["area"] == pytest.approx(4 * np.pi**2 * 0.5 * 0.2, rel=0.01)


def test_arrays_volumes_and_paths_give_one_mesh(nrrd):
    v = isomesh.read_volume(nrrd, frame="lps")  # the file's own frame, as the array is placed
    a = isomesh.extract(v, 77.0)
    b = isomesh.extract(blob(), 77.0, spacing=(0.5, 0.75, 1.25), origin=(-3.0, 2.0, 1.0))
    np.testing.assert_array_equal(b.vertices, a.vertices)
    np.testing.assert_array_equal(b.faces, a.faces)
    np.testing.assert_array_equal(b.normals, a.normals)
    # A path is read as the command reads it: in RAS+, the same mesh turned by 180 degrees about z.
    c = isomesh.extract(str(nrrd), 77.0)
    ras = np.array([-1.0, -1.0, 1.0], dtype=np.float32)
    np.testing.assert_array_equal(c.vertices, a.vertices * ras)
    np.testing.assert_array_equal(c.faces, a.faces)
    np.testing.assert_allclose(c.normals, a.normals * ras, atol=1e-6)
    # Arrays in any layout, read in place.
    d = isomesh.extract(np.asfortranarray(blob()), 77.0, spacing=(0.5, 0.75, 1.25), origin=(-3.0, 2.0, 1.0))
    np.testing.assert_array_equal(d.vertices, a.vertices)
    assert a.vertices.dtype == np.float32 and a.faces.dtype == np.uint32 and a.vertices.base is not None


def test_scenes_sample_and_mesh_as_the_command(tmp_path):
    s = isomesh.scene("sphere")
    assert s.iso == 0.0 and s.name == "sphere"
    samples = s.sample(resolution=32)
    vol = s.voxelize(resolution=32)
    np.testing.assert_array_equal(samples, vol.samples)
    assert samples.dtype == np.float32 and samples.shape == vol.samples.shape
    m = isomesh.extract(s, resolution=32)
    n = isomesh.extract("sphere", resolution=32)
    np.testing.assert_array_equal(m.vertices, n.vertices)
    ours, theirs = tmp_path / "a.ply", tmp_path / "b.ply"
    m.write(ours)
    assert run("extract", "sphere", "-r", "32", "-o", theirs, "--quiet").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    f = m.measure()
    assert f["closed"] and f["euler"] == 2
    assert f["area"] == pytest.approx(4 * np.pi * 0.36, rel=0.01)
    # Samples are the field: a signed distance, negated (positive inside).
    g = vol.spacing[0]
    k, j, i = np.unravel_index(np.argmax(samples), samples.shape)
    centre = np.array(vol.origin) + g * np.array([i, j, k])
    assert np.linalg.norm(centre) < g


def test_scene_files_are_read(tmp_path):
    f = tmp_path / "s.json"
    f.write_text('{"iso": 0, "field": {"type": "sphere", "radius": 0.5}}')
    assert isomesh.extract(isomesh.scene(str(f)), resolution=24).measure()["euler"] == 2


def test_render_gives_the_commands_picture(tmp_path):
    png = tmp_path / "c.png"
    assert run("render", "cloud", "--size", "40x30", "-o", png, "--quiet").returncode == 0
    ours = isomesh.render("cloud", size=(40, 30))
    assert ours.shape == (30, 40, 4) and ours.dtype == np.uint8
    np.testing.assert_array_equal(ours, read_png(png))
    assert ours[..., :3].std() > 5  # a picture, not a flat colour


def test_render_of_a_volume_matches_the_command(nrrd, tmp_path):
    png = tmp_path / "v.png"
    assert run("render", nrrd, "--size", "32x24", "-o", png, "--quiet").returncode == 0
    np.testing.assert_array_equal(isomesh.render(isomesh.read_volume(nrrd), size=(32, 24)), read_png(png))
    # The volume is in a patient frame (LPS, read in RAS+): seen from the front, as by the command;
    # and the tone map and exposure options are the command's.
    assert run("render", nrrd, "--size", "32x24", "--tone-map", "none", "--exposure", "1", "-o", png, "--quiet").returncode == 0
    np.testing.assert_array_equal(isomesh.render(str(nrrd), size=(32, 24), tone_map="none", exposure=1.0), read_png(png))
    with pytest.raises(ValueError, match="tone_map"):
        isomesh.render(str(nrrd), size=(8, 8), tone_map="aces")


@pytest.mark.parametrize("call,args", [
    (isomesh.scene, ["no-such-scene"]),
    (isomesh.read_volume, ["/no/such/file.nrrd"]),
    (isomesh.extract, ["no-such-scene"]),
])
def test_errors_carry_the_commands_message(call, args, tmp_path):
    r = run("extract", args[0], "-o", tmp_path / "x.ply")
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        call(*args)
    assert r.stderr.strip().endswith(str(e.value))


def test_bad_arguments_are_value_errors(nrrd, tmp_path):
    v = isomesh.read_volume(nrrd)
    with pytest.raises(ValueError, match="mc, mc33"):
        isomesh.extract(v, 1.0, method="dual")
    with pytest.raises(ValueError, match="format"):
        isomesh.extract(v, 50).write(tmp_path / "m.xyz")
    with pytest.raises(OSError, match="does not exist"):
        isomesh.extract(v, 50).write(tmp_path / "missing" / "m.ply")
    with pytest.raises(ValueError, match="transfer"):
        isomesh.render(v, transfer="purple")
    with pytest.raises(ValueError, match="iso"):
        isomesh.extract(blob(), None)


def test_help_is_readable():
    for f in (isomesh.marching_cubes, isomesh.extract, isomesh.render, isomesh.read_volume, isomesh.Mesh.measure,
              isomesh.Mesh.write, isomesh.Scene.sample):
        assert f.__doc__ and len(f.__doc__) > 60, f
    assert "Parameters" in isomesh.marching_cubes.__doc__ and "Returns" in isomesh.extract.__doc__


def test_component_filters_match_the_command(tmp_path):
    # The gyroid near its largest value falls into many pieces.
    whole = isomesh.extract("gyroid", 0.225, resolution=48)
    assert whole.pieces is None
    n = whole.measure()["components"]
    assert n > 2
    kept = isomesh.extract("gyroid", 0.225, resolution=48, keep_largest=2)
    assert kept.measure()["components"] == 2
    assert kept.pieces["before"] == n and kept.pieces["dropped"] == n - 2
    assert kept.triangle_count + kept.pieces["dropped_triangles"] == whole.triangle_count
    ours, theirs = tmp_path / "a.ply", tmp_path / "b.ply"
    kept.write(ours)
    assert run("extract", "gyroid", "-r", "48", "--iso", "0.225", "--keep-largest", "2", "-o", theirs, "--quiet").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    # In place on a mesh, with a size limit: every piece left has at least 50 triangles.
    report = whole.filter_components(min_triangles=50)
    assert report == whole.pieces and report["before"] == n
    assert whole.filter_components(min_triangles=50)["dropped"] == 0
    area = kept.measure()["area"]
    assert isomesh.extract("gyroid", 0.225, resolution=48, min_area=area).triangle_count == 0
    for bad in ({"keep_largest": -1}, {"min_triangles": 2.5}, {"min_area": float("nan")}, {"min_area": -1.0}):
        with pytest.raises(ValueError):
            isomesh.extract("gyroid", 0.225, resolution=16, **bad)
