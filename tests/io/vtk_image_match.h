#pragma once
// A volume read by isomesh against the vtkImageData it was written from:
// dims, spacing, origin (axis aligned) and every sample.
#include "isomesh/volume/dense_volume.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

namespace isomesh::test {

inline void expect_matches(const DenseVolume& v, vtkImageData* img) {
  int dims[3];
  img->GetDimensions(dims);
  ASSERT_EQ(v.dims(), (Index3{dims[0], dims[1], dims[2]}));
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(v.geometry().spacing[a], img->GetSpacing()[a]);
    EXPECT_EQ(v.geometry().origin[a], img->GetOrigin()[a]);
  }
  EXPECT_TRUE(v.geometry().axis_aligned());
  for (vtkIdType n = 0; n < img->GetNumberOfPoints(); ++n) {
    ASSERT_EQ(v.data()[n], float(img->GetPointData()->GetScalars()->GetComponent(n, 0))) << n;
  }
}

}  // namespace isomesh::test
