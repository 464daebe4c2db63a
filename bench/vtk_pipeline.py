"""The VTK pipeline a user would write instead of `isomesh extract` (the peer
of bench/end_to_end.sh): the format's reader, vtkFlyingEdges3D with normals,
vtkPLYWriter binary.

    /usr/bin/python3 bench/vtk_pipeline.py INPUT ISO OUT.ply [--raw-dims X,Y,Z --raw-type T]
"""
import sys

# The modules the pipeline needs, not the all-in-one `vtk` (which also loads
# the MPI overrides, whose NRRD reader fails without an MPI controller).
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
from vtkmodules.vtkIOImage import vtkImageReader2, vtkMetaImageReader, vtkNIFTIImageReader, vtkNrrdReader
from vtkmodules.vtkIOPLY import vtkPLYWriter


def reader_for(path, raw_dims, raw_type):
    lower = path.lower()
    if lower.endswith(".nii") or lower.endswith(".nii.gz"):
        r = vtkNIFTIImageReader()
    elif lower.endswith(".nrrd") or lower.endswith(".nhdr"):
        r = vtkNrrdReader()
    elif lower.endswith(".mha") or lower.endswith(".mhd"):
        r = vtkMetaImageReader()
    elif raw_dims:
        r = vtkImageReader2()
        r.SetFileDimensionality(3)
        r.SetDataExtent(0, raw_dims[0] - 1, 0, raw_dims[1] - 1, 0, raw_dims[2] - 1)
        r.SetDataByteOrderToLittleEndian()
        {"uint8": r.SetDataScalarTypeToUnsignedChar, "int16": r.SetDataScalarTypeToShort,
         "uint16": r.SetDataScalarTypeToUnsignedShort, "float32": r.SetDataScalarTypeToFloat,
         "float64": r.SetDataScalarTypeToDouble}[raw_type]()
    else:
        sys.exit("vtk_pipeline.py: no reader for " + path)
    r.SetFileName(path)
    return r


def main(argv):
    path, iso, out = argv[1], float(argv[2]), argv[3]
    raw_dims, raw_type = None, None
    rest = argv[4:]
    for i in range(0, len(rest), 2):
        if rest[i] == "--raw-dims":
            raw_dims = [int(x) for x in rest[i + 1].split(",")]
        elif rest[i] == "--raw-type":
            raw_type = rest[i + 1]
    reader = reader_for(path, raw_dims, raw_type)
    fe = vtkFlyingEdges3D()
    fe.SetInputConnection(reader.GetOutputPort())
    fe.SetValue(0, iso)
    fe.ComputeNormalsOn()
    writer = vtkPLYWriter()
    writer.SetInputConnection(fe.GetOutputPort())
    writer.SetFileTypeToBinary()
    writer.SetFileName(out)
    if not writer.Write():
        sys.exit("vtk_pipeline.py: write failed")


if __name__ == "__main__":
    main(sys.argv)
