#pragma once
// DICOM series: a folder of single-slice DICOM Part 10 files read as one
// volume (own parser, GDCM for compressed pixel data; PS3.3 image plane
// module for the geometry).
//
// Files that are not DICOM (no "DICM" after the preamble) and DICOM files
// without pixel data (DICOMDIR, reports) are skipped and counted in the
// notes; subfolders are not entered. The slices must form one series
// (SeriesInstanceUID) of equal rows and columns and orientation.
//
// Geometry: slices are ordered by ImagePositionPatient projected onto the
// slice normal (row x column direction cosines), whatever the file names;
// the slice spacing comes from those positions and must be uniform (5 %;
// a gap of about twice the spacing is reported as a missing slice). The
// volume's i axis runs along a row (the first three cosines), j down the
// columns, k along the normal: GridGeometry::axes holds them (orthonormal),
// the origin is the first slice's position, spacing x, y is PixelSpacing's
// column, row spacing. Values: stored values times RescaleSlope plus
// RescaleIntercept (Hounsfield units for CT), as float32.
//
// Fallbacks, each told in the notes: no ImagePositionPatient on any slice:
// order by InstanceNumber, spacing from SpacingBetweenSlices, else
// SliceThickness, else 1 mm; no ImageOrientationPatient: axis-aligned; no
// PixelSpacing: ImagerPixelSpacing, else 1 mm. One slice: the k spacing
// comes from SpacingBetweenSlices or SliceThickness (else 1 mm).
//
// Transfer syntaxes: implicit VR little endian, explicit VR little and big
// endian are read by the project's own parser; every compressed one GDCM
// decodes (JPEG baseline, extended and lossless, JPEG-LS, JPEG 2000, RLE) is
// first decompressed by GDCM, then read the same way, with a note saying so
// (and whether the syntax is lossy). Every failure throws InputError with
// one line "<folder or file>: <problem>", GDCM's and its codecs' own
// messages held back.
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/dense_volume.h"

#include <filesystem>

namespace isomesh {

DenseVolume read_dicom_series(const std::filesystem::path& folder, VolumeInfo* info = nullptr);
// The same, with 8- and 16-bit pixels kept as stored when every slice has the
// same pixel type and rescaling (read_dicom_series is their float copy).
SampleVolume read_dicom_series_samples(const std::filesystem::path& folder, VolumeInfo* info = nullptr);

}  // namespace isomesh
