"""isomesh: isosurfaces of volumes and density fields, fast and right.

``isomesh.marching_cubes`` takes the arguments of scikit-image 0.19's
``skimage.measure.marching_cubes`` and returns what it returns, so a script
changes only its import line::

    from isomesh import marching_cubes          # was: from skimage.measure import marching_cubes
    verts, faces, normals, values = marching_cubes(volume, level, spacing=(0.5, 0.5, 1.0))

The volume is read in place (C or Fortran order, strided views; uint8, int8,
uint16, int16, uint32, int32, float32, float64), meshed on all cores with the
GIL released, and the results are numpy arrays that own the mesher's buffers.

The library itself, numpy-first::

    vol = isomesh.read_volume("head.nii.gz")      # vol.samples: the stored samples, no copy
    mesh = isomesh.extract(vol, 49.1)             # mesh.vertices, mesh.faces, mesh.normals
    mesh.measure()["closed"], mesh.write("head.ply")
    fire = isomesh.scene("fire").sample(resolution=128)   # a float32 array
    picture = isomesh.render("cloud", size=(256, 256))    # (256, 256, 4) uint8 RGBA

Errors are Python exceptions with the command line's one-line messages
(ValueError for bad input, OSError for outputs that cannot be written).
"""

import numpy as _np

from . import _isomesh
from ._version import __version__

from ._isomesh import LabelMesh, Mesh, Scene, Volume, read_volume, scene, scene_names

__all__ = ["__version__", "marching_cubes", "read_volume", "extract", "labels", "render", "scene", "scene_names", "Volume", "Mesh",
           "LabelMesh", "Scene"]

_METHODS = {"lewiner": True, "lorensen": False, "_lorensen": False}


def _thread_count(threads):
    if threads is None:
        return 0
    threads = int(threads)
    if threads < 1:
        raise ValueError("threads must be at least one (or None for all cores).")
    return threads


def _count(name, value):
    n = int(value)
    if n != value or n < 0:
        raise ValueError(f"{name} must be a whole number of 0 or more.")
    return n


def _without_degenerate_faces(verts, faces, normals, values):
    """Merges vertices at equal positions and drops the faces that then name
    a vertex twice (scikit-image's ``allow_degenerate=False``)."""
    unique, first, inverse = _np.unique(verts, axis=0, return_index=True, return_inverse=True)
    merged = inverse.reshape(-1)[faces]
    keep = (merged[:, 0] != merged[:, 1]) & (merged[:, 1] != merged[:, 2]) & (merged[:, 0] != merged[:, 2])
    return unique, merged[keep].astype(_np.int32), normals[first], values[first]


def marching_cubes(volume, level=None, *, spacing=(1.0, 1.0, 1.0), gradient_direction="descent", step_size=1,
                   allow_degenerate=True, method="lewiner", mask=None, threads=None, min_edge_fraction=1e-6):
    """Isosurface of a 3-D array, as scikit-image's ``marching_cubes``.

    Call-compatible with ``skimage.measure.marching_cubes`` (scikit-image
    0.19): the same arguments, return values, dtypes, coordinate order and
    errors. ``method='lewiner'`` runs isomesh's topology-correct marching
    cubes (the surface of the trilinear interpolant of the samples, mc33),
    ``method='lorensen'`` its classic one (mc).

    Parameters
    ----------
    volume : (M, N, P) numpy.ndarray
        The samples. uint8, int8, uint16, int16, uint32, int32, float32 and
        float64 arrays in any memory order (and strided views) are read in
        place; values are taken as float32, as scikit-image converts them.
        Other dtypes are converted to float32 first.
    level : float, optional
        The isovalue. Default: the middle of the volume's range. Must lie
        within the range. Samples at or above ``level`` are inside (where
        scikit-image counts only those above, and so leaves holes where
        samples equal the level).
    spacing : length-3 sequence of float, optional
        Sample spacing along the array's axes (M, N, P). Vertices are scaled
        by it; normals are those of the unscaled array, as in scikit-image.
    gradient_direction : {'descent', 'ascent'}, optional
        'descent' (the object holds the higher values) winds the faces as
        scikit-image does for it, 'ascent' the other way. Normals always
        point towards lower values.
    step_size : int, optional
        Mesh every ``step_size``-th sample along each axis (a coarser mesh).
    allow_degenerate : bool, optional
        With False, faces with two vertices at one position are removed.
        isomesh keeps vertices apart by default (``min_edge_fraction``), so
        there are none to remove unless that is 0.
    method : {'lewiner', 'lorensen'}, optional
        'lewiner': topology-correct marching cubes (mc33); 'lorensen': the
        classic table (mc). ('_lorensen' is taken as 'lorensen'.)
    mask : (M, N, P) bool array, optional
        Only cells whose far corner is True are meshed (scikit-image's rule);
        the surface ends in an open boundary where the mask ends.
    threads : int, optional
        Threads to mesh with (isomesh only). Default: all cores.
    min_edge_fraction : float, optional
        Vertices are kept at least this fraction of an edge from its samples,
        so that samples equal to ``level`` give no coincident vertices or
        zero-area faces (isomesh only). 0 keeps the raw interpolation.

    Returns
    -------
    verts : (V, 3) float32 array (float64 when spacing is not all ones)
        Vertex positions in array index order (M, N, P), times ``spacing``.
    faces : (F, 3) int32 array
        Triangles as indices into ``verts``.
    normals : (V, 3) float32 array
        Unit vertex normals from the volume's central differences, pointing
        towards lower values.
    values : (V,) float32 array
        scikit-image's measure of the data near each vertex: the largest
        spread of samples (max - min, the level counted in both) over the
        meshed cells holding the vertex.

    Raises
    ------
    ValueError
        The volume is not a 3-D array or is smaller than 2 x 2 x 2, the level
        is outside the data range, ``spacing`` is not of length 3,
        ``step_size`` is below 1, the mask's shape is not the volume's, or a
        name (method, gradient_direction) is unknown.
    RuntimeError
        No surface was found at ``level``.
    """
    if method not in _METHODS:
        raise ValueError("method should be one of 'lewiner', 'lorensen' or '_lorensen'.")
    if not isinstance(volume, _np.ndarray) or volume.ndim != 3:
        raise ValueError("Input volume should be a 3D numpy array.")
    if volume.shape[0] < 2 or volume.shape[1] < 2 or volume.shape[2] < 2:
        raise ValueError("Input array must be at least 2x2x2.")
    if not _isomesh.readable_in_place(volume):
        volume = _np.ascontiguousarray(volume, _np.float32)
    low, high = _np.float32(volume.min()), _np.float32(volume.max())
    if level is None:
        level = 0.5 * (low + high)
    else:
        level = float(level)
        if level < low or level > high:
            raise ValueError("Surface level must be within volume data range.")
    if len(spacing) != 3:
        raise ValueError("`spacing` must consist of three floats.")
    step_size = int(step_size)
    if step_size < 1:
        raise ValueError("step_size must be at least one.")
    if mask is not None:
        if not mask.shape == volume.shape:
            raise ValueError("volume and mask must have the same shape.")
        mask = _np.asarray(mask, dtype=bool).view(_np.uint8)  # flags of one byte, read in place
    if gradient_direction not in ("descent", "ascent"):
        raise ValueError("Incorrect input %s in `gradient_direction`, see docstring." % (gradient_direction,))
    min_edge_fraction = float(min_edge_fraction)
    if not 0.0 <= min_edge_fraction < 0.5:
        raise ValueError("min_edge_fraction must be in [0, 0.5).")

    verts, faces, normals, values = _isomesh.marching_cubes_in_place(
        volume, float(level), step_size, _METHODS[method], mask, _thread_count(threads), min_edge_fraction,
        gradient_direction == "descent")
    if not len(verts):
        raise RuntimeError("No surface found at the given iso value.")
    if not _np.array_equal(spacing, (1, 1, 1)):
        verts = verts * _np.r_[spacing]
    if not allow_degenerate:
        return _without_degenerate_faces(verts, faces, normals, values)
    return verts, faces, normals, values


def extract(source, iso=None, *, method="mc", resolution=128, threads=None, min_edge_fraction=1e-6, normals=True,
            spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), keep_largest=0, min_triangles=0, min_area=0.0):
    """An isosurface as a Mesh, as ``isomesh extract`` makes it.

    Parameters
    ----------
    source : Volume, Scene, numpy.ndarray, str or path
        A volume (read_volume, Scene.voxelize), a scene (sampled at
        ``resolution``), an array samples[k, j, i] (x fastest, read in place,
        placed by ``spacing`` and ``origin``), or what the command takes as
        INPUT: a volume file, a scene file or a built-in scene's name.
    iso : float, optional
        The threshold; inside is at or above it. Default: the scene's, else
        Otsu's threshold of the volume's samples, as ``isomesh info``
        suggests it (needed for arrays).
    method : {'mc', 'mc33'}
        Classic marching cubes (the command's default) or topology-correct
        (the trilinear interpolant's surface).
    resolution : int
        Voxels across a scene's longest side.
    threads : int, optional
        Threads to use (default: all cores). The mesh does not depend on it.
    min_edge_fraction : float
        Vertices are kept this fraction of an edge from samples (0: raw).
    normals : bool
        Compute vertex normals.
    spacing, origin : (x, y, z)
        For arrays only: sample spacing and the position of samples[0, 0, 0].
    keep_largest, min_triangles, min_area : int, int, float
        Connected pieces to keep, as ``extract --keep-largest`` and
        ``--min-component`` do: pieces with fewer triangles or less area
        (world units squared) are dropped, then all but the ``keep_largest``
        of largest area (0: no limit). ``Mesh.pieces`` says what was dropped.

    Returns
    -------
    Mesh
        ``vertices`` (V, 3) float32 in world coordinates (x, y, z),
        ``faces`` (F, 3) uint32 counter-clockwise seen from outside,
        ``normals`` (V, 3) float32 pointing outward; ``measure()``, ``write(path)``,
        ``filter_components(...)``, ``pieces``.
    """
    return _isomesh.extract(source, iso, method=method, resolution=int(resolution), threads=_optional_threads(threads),
                            min_edge_fraction=float(min_edge_fraction), normals=bool(normals), spacing=list(spacing),
                            origin=list(origin), keep_largest=_count("keep_largest", keep_largest),
                            min_triangles=_count("min_triangles", min_triangles), min_area=float(min_area))


def labels(source, *, labels=None, background=0, multi_material=False, smooth=0, threads=None, spacing=(1.0, 1.0, 1.0),
           origin=(0.0, 0.0, 0.0)):
    """The surfaces of every label of a label map, in one pass, as ``isomesh labels`` makes them.

    Parameters
    ----------
    source : Volume, numpy.ndarray, str or path
        A label map: a volume (read_volume), an integer array samples[k, j, i]
        (x fastest; copied, floats must hold integers; placed by ``spacing``
        and ``origin``), or a volume file.
    labels : sequence of int, optional
        The labels to mesh (default: every label but the background).
    background : int
        The label that is not meshed.
    multi_material : bool
        The interfaces between labels instead, each once (SurfaceNets):
        ``outside_labels`` then gives the label in front of each triangle.
    smooth : int
        Smoothing iterations of the interface mesh, each vertex kept in its
        cell; without ``multi_material`` the result is still the interfaces
        (``surface(label)`` takes one label's closed surface out of them).
    threads : int, optional
        Threads to use (default: all cores). The mesh does not depend on it.
    spacing, origin : (x, y, z)
        For arrays only.

    Returns
    -------
    LabelMesh
        ``vertices`` (V, 3) float32, ``faces`` (F, 3) uint32, ``labels`` (F,)
        int32 (the label behind each triangle), ``outside_labels`` (F,) int32
        or None, ``names`` {label: name} from the tables beside a file,
        ``surface(label)`` -> (vertices, faces), ``figures()`` (per label:
        triangles, area, volume, voxels, voxel_volume), ``write(path)``.
    """
    chosen = None if labels is None else [int(l) for l in labels]
    return _isomesh.labels(source, labels=chosen, background=int(background), multi_material=bool(multi_material),
                           smooth=_count("smooth", smooth), threads=_optional_threads(threads), spacing=list(spacing),
                           origin=list(origin))


def render(source, *, size=(512, 512), transfer=None, step=0.5, shadow_step=1.0, optical_depth=None, ambient=0.1,
           resolution=128, threads=None, exposure=0.0, tone_map="filmic"):
    """A ray-marched picture of the volume itself, as ``isomesh render`` makes it.

    Parameters
    ----------
    source : Volume, Scene, str or path
        A volume, a scene, or the command's INPUT (volume file, scene file,
        built-in scene name). Scenes are marched through their field.
    size : (width, height)
        Pixels.
    transfer : str, optional
        'bone', 'skin', 'fire', 'cloud' or 'ramp:LO:HI'. Default: by source
        (presets for fire and cloud, bone for CT, else a ramp from Otsu's
        threshold or the scene's).
    step, shadow_step : float
        Ray and shadow-ray steps, in voxels.
    optical_depth : float, optional
        Optical depth of density 1 across the bounds' diagonal (default: the
        transfer function's).
    ambient : float
        Unshadowed light scattered isotropically (the command's --ambient).
    resolution : int
        Voxels across a scene's longest side (sets the step's length).
    threads : int, optional
        Threads to use (default: all cores).
    exposure : float
        Stops: the linear picture times 2**exposure before the tone map.
    tone_map : {'filmic', 'reinhard', 'none'}
        Applied in linear light before sRGB (the command's --tone-map).

    The view is the command's: it frames what is visible (99% of the
    density), scans in a patient frame upright from the front.

    Returns
    -------
    numpy.ndarray
        (height, width, 4) uint8, sRGB, row 0 at the top, alpha 255.
    """
    return _isomesh.render(source, size=(int(size[0]), int(size[1])), transfer=transfer, step=float(step),
                           shadow_step=float(shadow_step), optical_depth=optical_depth, ambient=float(ambient),
                           resolution=int(resolution), threads=_optional_threads(threads), exposure=float(exposure),
                           tone_map=str(tone_map))


def _optional_threads(threads):
    n = _thread_count(threads)
    return None if n == 0 else n
