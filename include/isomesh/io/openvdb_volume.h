#pragma once
// OpenVDB files (.vdb) through OpenVDB's own IO, as dense volumes.
//
// Read: the grid named `grid_name`, or when it is empty the first FloatGrid,
// else the first DoubleGrid, in the order OpenVDB lists a file's grids (by
// name). The index bounding box of its
// active voxels is densified: every voxel of the box gets the tree's value
// there (inactive voxels and tiles their stored value, the background where
// nothing is stored). Spacing is the voxel size, the origin the world
// position of the box's minimum index; a linear transform that rotates,
// mirrors or scales the axes unevenly goes into GridGeometry::axes when the
// index axes stay orthogonal, else the read fails. Level sets (negative
// inside) are negated, as isomesh's inside is f >= iso; VolumeInfo says so.
// A grid without active voxels, or whose box exceeds 2^33 samples, fails.
// Every failure throws InputError with one line "<path>: <problem>"
// (a grid that is missing or not float lists the file's grids and types).
// OpenVDB trusts its input, so it reads the file in a child process with
// bounded memory and time: a damaged file that would make it crash, loop or
// allocate without end fails as an InputError too.
//
// Write: one FloatGrid (fog volume, background 0) holding every sample of
// the volume as an active voxel at index (i, j, k), with a linear transform
// giving the volume's spacing, axes and origin; written through an
// OutputFile (output_file.h). Failures throw OutputError or WriteError
// "<path>: <problem>".
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sparse_volume.h"

#include <filesystem>
#include <string>

namespace isomesh {

DenseVolume read_openvdb(const std::filesystem::path& path, const std::string& grid_name = "",
                         VolumeInfo* info = nullptr);

// Checks, before any long work, that an OpenVDB file could be written to
// `path` (check_output: throws OutputError). Where io's stand-ins are linked
// (without_libraries.h), throws LibraryNeeded instead.
void check_openvdb_output(const std::filesystem::path& path);
void write_openvdb(const std::filesystem::path& path, const DenseVolume& volume,
                   const std::string& grid_name = "density");

// Write: the sparse grid itself (SparseVolume::write_vdb: stored samples
// active, stand-ins on their side of the threshold inactive), likewise.
// Read back, its active box densifies to samples whose mesh is the sparse one.
void write_openvdb(const std::filesystem::path& path, const SparseVolume& volume,
                   const std::string& grid_name = "density");

}  // namespace isomesh
