"""isomesh.labels: the label meshers from Python, against the command on the
same files (the same bytes, the same figures) and on arrays of every integer
dtype and memory order."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import isomesh

BUILD = Path(os.environ.get("ISOMESH_BUILD_DIR", Path(__file__).resolve().parents[2] / "build"))
DATA = Path(os.environ.get("ISOMESH_DATA_DIR", Path(__file__).resolve().parents[2] / "cache" / "data"))
COMMAND = BUILD / "bin" / "isomesh"
ATLAS = DATA / "aal.nii.gz"


def blobs(shape=(14, 15, 16), seed=2):
    """Three labels: a ball of 1 holding a ball of 2, a box of 3; the rest 0."""
    z, y, x = np.mgrid[: shape[0], : shape[1], : shape[2]]
    r2 = (x - 6.3) ** 2 + (y - 7.1) ** 2 + (z - 6.8) ** 2
    a = np.zeros(shape, np.int32)
    a[r2 < 25] = 1
    a[r2 < 6] = 2
    a[2:6, 2:12, 11:14] = 3
    return a


@pytest.mark.parametrize("dtype", [np.uint8, np.int8, np.uint16, np.int16, np.uint32, np.int32, np.float32, np.float64])
def test_every_dtype_and_order_gives_the_same_surfaces(dtype):
    a = blobs().astype(dtype)
    reference = isomesh.labels(blobs().astype(np.uint8))
    for array in (a, np.asfortranarray(a), a[:, ::-1, :][:, ::-1, :]):
        m = isomesh.labels(array)
        assert np.array_equal(m.faces, reference.faces)
        assert np.array_equal(m.labels, reference.labels)
        assert np.array_equal(m.vertices, reference.vertices)


def test_each_label_is_closed_and_the_interfaces_enclose_its_voxels():
    a = blobs()
    per_label = isomesh.labels(a, spacing=(0.5, 1.0, 2.0))
    assert sorted(set(per_label.labels.tolist())) == [1, 2, 3]
    assert per_label.outside_labels is None
    for f in per_label.figures():
        v, faces = per_label.surface(f["label"])
        assert len(faces) == f["triangles"]
        # Every edge used twice, in opposite directions: closed and oriented.
        edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
        assert len({tuple(e) for e in edges.tolist()}) == len(edges)
        assert {tuple(e) for e in edges.tolist()} == {tuple(e) for e in edges[:, ::-1].tolist()}
        assert 0.9 * f["voxel_volume"] < f["volume"] < f["voxel_volume"]
    net = isomesh.labels(a, multi_material=True, spacing=(0.5, 1.0, 2.0))
    assert net.outside_labels is not None and len(net.outside_labels) == len(net.faces)
    for f in net.figures():
        if f["label"] != 0:
            assert f["volume"] == pytest.approx(f["voxel_volume"], rel=1e-9)
            assert f["voxel_volume"] == (a == f["label"]).sum() * 1.0


def test_selection_background_and_errors():
    a = blobs()
    assert sorted(set(isomesh.labels(a, labels=[2, 3]).labels.tolist())) == [2, 3]
    assert sorted(set(isomesh.labels(a, background=1).labels.tolist())) == [0, 2, 3]
    with pytest.raises(ValueError, match=r"labels: sample \(1, 1, 1\) is 0.5, not an integer label"):
        b = a.astype(np.float32)
        b[1, 1, 1] = 0.5
        isomesh.labels(b)
    with pytest.raises(ValueError, match="smooth"):
        isomesh.labels(a, smooth=-1)
    with pytest.raises(ValueError, match="not a procedural scene"):
        isomesh.labels("sphere")


@pytest.mark.skipif(not ATLAS.exists(), reason="the AAL atlas is not in the data cache (scripts/fetch_data.sh)")
def test_atlas_as_the_command_gives_it(tmp_path):
    m = isomesh.labels(ATLAS)
    assert len(m.faces) == 1357012
    assert m.names[1] == "Precentral_L"
    out = tmp_path / "py.ply"
    m.write(out)
    # The command's file differs only by its comment lines (names and colours): the same body.
    r = subprocess.run([str(COMMAND), "labels", str(ATLAS), "-o", str(tmp_path / "cli.ply"), "--stats", str(tmp_path / "s.json"),
                        "-q"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    ours, theirs = out.read_bytes(), (tmp_path / "cli.ply").read_bytes()
    assert ours[ours.index(b"end_header\n"):] == theirs[theirs.index(b"end_header\n"):]
    stats = json.loads((tmp_path / "s.json").read_text())
    figures = {f["label"]: f for f in m.figures()}
    for row in stats["labels"]:
        f = figures[row["label"]]
        assert f["triangles"] == row["triangles"] and f["name"] == row["name"] and f["voxels"] == row["voxels"]
        assert f["area"] == pytest.approx(row["area"], rel=1e-12)
        assert f["volume"] == pytest.approx(row["volume"], rel=1e-9)
