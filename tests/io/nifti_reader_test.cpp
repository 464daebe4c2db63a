// NIfTI-1: volumes written by VTK's vtkNIFTIImageWriter read back exactly;
// hand-written headers for what that writer cannot set (sform, qform with
// qfac -1, rotations, scaling, byte order, units), where every sample must
// land at the header's world position (checked against the formula and
// against VTK's own reader and matrices); and every kind of bad file.
#include "volume_test_util.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdint>

namespace isomesh::test {
namespace {

using Nifti = VolumeFiles;

// The fields of a NIfTI-1 header this test sets; the rest are zero.
struct Header {
  std::int32_t sizeof_hdr = 348;
  std::int16_t dim[8] = {3, 4, 3, 2, 1, 1, 1, 1};
  std::int16_t datatype = 4;  // int16
  std::int16_t bitpix = 16;
  float pixdim[8] = {1, 0.5f, 0.75f, 2.0f, 1, 1, 1, 1};
  float vox_offset = 352;
  float scl_slope = 0, scl_inter = 0;
  std::uint8_t xyzt_units = 2;  // mm
  std::int16_t qform_code = 0, sform_code = 0;
  float quatern[3] = {0, 0, 0};
  float qoffset[3] = {0, 0, 0};
  float srow[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  std::string magic = std::string("n+1\0", 4);
  std::endian order = std::endian::little;

  Bytes bytes() const {
    Bytes h(352, '\0');
    auto put = [&](std::size_t at, auto v) {
      const Bytes b = bytes_of(std::vector<decltype(v)>{v}, order);
      h.replace(at, b.size(), b);
    };
    put(0, sizeof_hdr);
    for (int n = 0; n < 8; ++n) put(std::size_t(40 + 2 * n), dim[n]);
    put(70, datatype);
    put(72, bitpix);
    for (int n = 0; n < 8; ++n) put(std::size_t(76 + 4 * n), pixdim[n]);
    put(108, vox_offset);
    put(112, scl_slope);
    put(116, scl_inter);
    h[123] = char(xyzt_units);
    put(252, qform_code);
    put(254, sform_code);
    for (int n = 0; n < 3; ++n) put(std::size_t(256 + 4 * n), quatern[n]);
    for (int n = 0; n < 3; ++n) put(std::size_t(268 + 4 * n), qoffset[n]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) put(std::size_t(280 + 16 * r + 4 * c), srow[r][c]);
    }
    h.replace(344, 4, magic);
    return h;
  }
  std::size_t samples() const {
    std::size_t n = 1;
    for (int a = 1; a <= dim[0]; ++a) n *= std::size_t(dim[a]);
    return n;
  }
};

// int16 samples whose value is their linear index in the file, times 3, minus 7.
Bytes int16_data(const Header& h) {
  std::vector<std::int16_t> v(h.samples());
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = std::int16_t(int(n) * 3 - 7);
  return bytes_of(v, h.order);
}
float stored_value(std::size_t linear) { return float(int(linear) * 3 - 7); }

Vec3 sform_world(const Header& h, double i, double j, double k) {
  Vec3 p;
  for (int r = 0; r < 3; ++r) p[r] = h.srow[r][0] * i + h.srow[r][1] * j + h.srow[r][2] * k + h.srow[r][3];
  return p;
}

// The NIfTI-1 qform: R (pixdim1 i, pixdim2 j, qfac pixdim3 k) + qoffset.
Vec3 qform_world(const Header& h, double i, double j, double k) {
  const double b = h.quatern[0], c = h.quatern[1], d = h.quatern[2];
  const double a = std::sqrt(std::max(0.0, 1.0 - b * b - c * c - d * d));
  const double R[3][3] = {{a * a + b * b - c * c - d * d, 2 * b * c - 2 * a * d, 2 * b * d + 2 * a * c},
                          {2 * b * c + 2 * a * d, a * a + c * c - b * b - d * d, 2 * c * d - 2 * a * b},
                          {2 * b * d - 2 * a * c, 2 * c * d + 2 * a * b, a * a + d * d - c * c - b * b}};
  const double qfac = h.pixdim[0] < 0 ? -1.0 : 1.0;
  const double x[3] = {h.pixdim[1] * i, h.pixdim[2] * j, qfac * h.pixdim[3] * k};
  Vec3 p;
  for (int r = 0; r < 3; ++r) p[r] = R[r][0] * x[0] + R[r][1] * x[1] + R[r][2] * x[2] + h.qoffset[r];
  return p;
}

void expect_near(const Vec3& a, const Vec3& b, const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-5 * (1 + std::abs(b[c]))) << what << " component " << c;
}

// Ours against the header's formula, sample by sample, in file order; and
// against VTK's reader: VTK's point (I, J, K) at VTK's matrix times its
// structured coordinates holds the same value as our sample at that position.
void expect_geometry(const fs::path& p, const Header& h, bool use_sform, bool use_qform) {
  VolumeInfo info;
  const DenseVolume v = read_volume(p, {}, &info);
  const GridGeometry& g = v.geometry();
  ASSERT_EQ(v.dims(), (Index3{h.dim[1], h.dim[0] >= 2 ? h.dim[2] : 1, h.dim[0] >= 3 ? h.dim[3] : 1}));
  for (Index k = 0; k < g.nz(); ++k) {
    for (Index j = 0; j < g.ny(); ++j) {
      for (Index i = 0; i < g.nx(); ++i) {
        ASSERT_EQ(v.at(i, j, k), stored_value(std::size_t(g.linear(i, j, k)))) << i << " " << j << " " << k;
        const Vec3 expected = use_sform ? sform_world(h, double(i), double(j), double(k))
                              : use_qform ? qform_world(h, double(i), double(j), double(k))
                                          : Vec3(h.pixdim[1] * double(i), h.pixdim[2] * double(j), h.pixdim[3] * double(k));
        expect_near(g.world(double(i), double(j), double(k)), expected, "formula");
      }
    }
  }

  CapturedOutput quiet;  // VTK may warn (sform flipped against the qform)
  auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  reader->SetFileName(p.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  vtkMatrix4x4* m = use_sform ? reader->GetSFormMatrix() : use_qform ? reader->GetQFormMatrix() : nullptr;
  int d[3];
  img->GetDimensions(d);
  const double* s = img->GetSpacing();
  const double* o = img->GetOrigin();
  for (int K = 0; K < d[2]; ++K) {
    for (int J = 0; J < d[1]; ++J) {
      for (int I = 0; I < d[0]; ++I) {
        const vtkIdType id = I + d[0] * (J + d[1] * vtkIdType(K));
        const double value = img->GetPointData()->GetScalars()->GetComponent(id, 0);
        const double local[4] = {o[0] + I * s[0], o[1] + J * s[1], o[2] + K * s[2], 1.0};
        double world[4] = {local[0], local[1], local[2], 1.0};
        if (m) m->MultiplyPoint(local, world);
        // Our sample holding this value.
        const std::size_t linear = std::size_t((value + 7) / 3);
        const Index i = Index(linear) % g.nx(), j = Index(linear) / g.nx() % g.ny(), k = Index(linear) / (g.nx() * g.ny());
        expect_near(g.world(double(i), double(j), double(k)), Vec3(world[0], world[1], world[2]),
                    "VTK's point " + std::to_string(I) + " " + std::to_string(J) + " " + std::to_string(K));
      }
    }
  }
}

TEST_F(Nifti, VtkWriterRoundTripsNiiAndNiiGz) {
  for (int type : {VTK_SHORT, VTK_FLOAT, VTK_UNSIGNED_CHAR, VTK_DOUBLE}) {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(5, 4, 3);
    img->SetSpacing(0.5, 0.25, 2.5);
    img->SetOrigin(-10.5, 20.25, 100);
    img->AllocateScalars(type, 1);
    for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n * 4));
    for (const char* name : {"v.nii", "v.nii.gz"}) {
      SCOPED_TRACE(std::string(name) + " type " + std::to_string(type));
      auto w = vtkSmartPointer<vtkNIFTIImageWriter>::New();
      w->SetInputData(img);
      w->SetFileName(path(name).c_str());
      w->Write();
      VolumeInfo info;
      const DenseVolume v = read_volume(path(name), {}, &info);
      ASSERT_EQ(v.dims(), (Index3{5, 4, 3}));
      EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 0.25, 2.5));
      EXPECT_EQ(v.geometry().origin, Vec3(-10.5, 20.25, 100));
      EXPECT_TRUE(v.geometry().axis_aligned());
      for (vtkIdType n = 0; n < 60; ++n) ASSERT_EQ(v.data()[n], float(n * 4)) << n;
      EXPECT_EQ(info.format, "NIfTI-1");
      EXPECT_EQ(info.rescale_slope, 1.0);
      EXPECT_EQ(info.rescale_intercept, 0.0);
    }
  }
}

TEST_F(Nifti, SformPermutedAndMirrored) {
  Header h;
  h.sform_code = 1;
  // i along -y, j along +z, k along -x: an LPS-like stack (determinant > 0).
  const float rows[3][4] = {{0, 0, -2, 10}, {-0.5f, 0, 0, 20}, {0, 0.75f, 0, 30}};
  std::memcpy(h.srow, rows, sizeof rows);
  const fs::path p = file("s.nii", h.bytes() + int16_data(h));
  expect_geometry(p, h, true, false);
  const GridGeometry g = read_volume(p).geometry();
  EXPECT_EQ(g.spacing, Vec3(0.5, 0.75, 2));
  EXPECT_EQ(g.axes, glm::dmat3(Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0)));
  EXPECT_EQ(g.origin, Vec3(10, 20, 30));

  // A mirroring sform without a qform: VTK reverses the slices; we do not.
  Header m;
  m.sform_code = 2;
  const float mirror[3][4] = {{-0.5f, 0, 0, 5}, {0, 0.75f, 0, -6}, {0, 0, 2, 7}};
  std::memcpy(m.srow, mirror, sizeof mirror);
  const fs::path q = file("m.nii", m.bytes() + int16_data(m));
  expect_geometry(q, m, true, false);
  VolumeInfo info;
  EXPECT_NEAR(glm::determinant(read_volume(q, {}, &info).geometry().axes), -1.0, 1e-15);
  EXPECT_NE(std::find(info.notes.begin(), info.notes.end(), "world frame: RAS+ from the sform (aligned)"), info.notes.end());
  // Samples are read in file order here, uncompressed or gzip (VTK, which
  // reverses the slices, decodes only 64-bit integers).
  const std::string reversed = "VTK reversed the slices (qfac -1); read back in file order";
  EXPECT_EQ(std::find(info.notes.begin(), info.notes.end(), reversed), info.notes.end());
  const fs::path qz = file("m.nii.gz", gzip(m.bytes() + int16_data(m)));
  expect_geometry(qz, m, true, false);
  const DenseVolume plain = read_volume(q), inflated = read_volume(qz, {}, &info);
  EXPECT_EQ(std::find(info.notes.begin(), info.notes.end(), reversed), info.notes.end());
  ASSERT_EQ(plain.size(), inflated.size());
  EXPECT_EQ(std::memcmp(plain.data(), inflated.data(), plain.size() * sizeof(float)), 0);
}

// The two paths to the samples, uncompressed (read in pieces) and gzip
// (inflated into the volume), give the same volume bit for bit, and the
// values the formula gives: every datatype both take, both byte orders, with
// and without scaling, in file order under a mirroring sform and a qform with
// qfac -1.
TEST_F(Nifti, UncompressedAndGzipReadTheSameSamples) {
  struct Type {
    std::int16_t code, bitpix;
  };
  const Type types[] = {{2, 8}, {256, 8}, {4, 16}, {512, 16}, {8, 32}, {768, 32}, {16, 32}, {64, 64}};
  auto data = [](const Header& h) {
    const std::size_t n = h.samples();
    switch (h.datatype) {
      case 2: { std::vector<std::uint8_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::uint8_t(i * 37 % 256); return bytes_of(v, h.order); }
      case 256: { std::vector<std::int8_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::int8_t(int(i * 37 % 256) - 128); return bytes_of(v, h.order); }
      case 4: { std::vector<std::int16_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::int16_t(int(i * 997 % 60000) - 30000); return bytes_of(v, h.order); }
      case 512: { std::vector<std::uint16_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::uint16_t(i * 997 % 65536); return bytes_of(v, h.order); }
      case 8: { std::vector<std::int32_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::int32_t(i * 123456789 % 2000000000) - 1000000000; return bytes_of(v, h.order); }
      case 768: { std::vector<std::uint32_t> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = std::uint32_t(i * 123456789u % 4000000000u); return bytes_of(v, h.order); }
      case 16: { std::vector<float> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = float(i) * 0.37f - 5.0f; return bytes_of(v, h.order); }
      default: { std::vector<double> v(n); for (std::size_t i = 0; i < n; ++i) v[i] = double(i) * 0.37 - 5.0; return bytes_of(v, h.order); }
    }
  };
  int cases = 0;
  for (const Type& t : types)
    for (std::endian order : {std::endian::little, std::endian::big})
      for (bool scaled : {false, true})
        for (int frame = 0; frame < 2; ++frame) {
          Header h;
          h.datatype = t.code;
          h.bitpix = t.bitpix;
          h.order = order;
          if (scaled) h.scl_slope = 2.5f, h.scl_inter = -1000.0f;
          if (frame == 0) {
            h.sform_code = 2;
            const float mirror[3][4] = {{-0.5f, 0, 0, 5}, {0, 0.75f, 0, -6}, {0, 0, 2, 7}};
            std::memcpy(h.srow, mirror, sizeof mirror);
          } else {
            h.qform_code = 1;
            h.pixdim[0] = -1.0f;  // qfac -1
          }
          SCOPED_TRACE(testing::Message() << "datatype " << t.code << (order == std::endian::big ? " big" : " little") << (scaled ? " scaled" : "")
                                          << " frame " << frame);
          const Bytes bytes = h.bytes() + data(h);
          const std::string stem = std::to_string(cases++);
          VolumeInfo plain_info, gz_info;
          const DenseVolume plain = read_volume(file(stem + "t.nii", bytes), {}, &plain_info);
          const DenseVolume gz = read_volume(file(stem + "t.nii.gz", gzip(bytes)), {}, &gz_info);
          ASSERT_EQ(plain.dims(), gz.dims());
          EXPECT_EQ(plain.geometry().origin, gz.geometry().origin);
          EXPECT_EQ(plain.geometry().spacing, gz.geometry().spacing);
          EXPECT_EQ(plain.geometry().axes, gz.geometry().axes);
          EXPECT_EQ(std::memcmp(plain.data(), gz.data(), plain.size() * sizeof(float)), 0);
          for (std::size_t i = 0; i < plain.size(); ++i) {
            double v = 0.0;
            switch (h.datatype) {
              case 2: v = double(i * 37 % 256); break;
              case 256: v = double(int(i * 37 % 256) - 128); break;
              case 4: v = double(int(i * 997 % 60000) - 30000); break;
              case 512: v = double(i * 997 % 65536); break;
              case 8: v = double(std::int32_t(i * 123456789 % 2000000000) - 1000000000); break;
              case 768: v = double(std::uint32_t(i * 123456789u % 4000000000u)); break;
              case 16: v = double(float(i) * 0.37f - 5.0f); break;
              default: v = double(i) * 0.37 - 5.0; break;
            }
            ASSERT_EQ(plain.data()[i], float(scaled ? 2.5 * v - 1000.0 : v)) << i;
          }
          EXPECT_EQ(plain_info.rescale_slope, gz_info.rescale_slope);
          EXPECT_EQ(plain_info.rescale_intercept, gz_info.rescale_intercept);
          // At the stored type: 8- and 16-bit integers kept, and read through
          // their value table the same floats, bit for bit.
          const bool kept = t.bitpix <= 16;
          for (const char* ext : {"t.nii", "t.nii.gz"}) {
            SampleVolume s = read_volume_samples(path(stem + ext));
            EXPECT_EQ(s.is_float(), !kept) << ext;
            if (kept) {
              EXPECT_EQ(s.bytes(), plain.size() * std::size_t(t.bitpix / 8)) << ext;
            }
            EXPECT_EQ(s.geometry().axes, plain.geometry().axes);
            const DenseVolume copy = std::move(s).to_dense();
            ASSERT_EQ(copy.size(), plain.size());
            EXPECT_EQ(std::memcmp(copy.data(), plain.data(), plain.size() * sizeof(float)), 0) << ext;
          }
        }
  EXPECT_EQ(cases, 64);
}

TEST_F(Nifti, QformRotationsWithQfacBothWays) {
  struct Case {
    float b, c, d, qfac;
  };
  const double s15 = std::sin(M_PI / 12), s45 = std::sin(M_PI / 4);
  for (const Case cs : {Case{0, 0, float(s15), -1}, Case{0, 0, float(s15), 1}, Case{float(s45), 0, 0, -1},
                        Case{0.1f, -0.2f, 0.3f, 1}, Case{0, 0, 1, -1}}) {
    SCOPED_TRACE(std::to_string(cs.b) + " " + std::to_string(cs.c) + " " + std::to_string(cs.d) + " qfac " + std::to_string(cs.qfac));
    Header h;
    h.qform_code = 1;
    h.quatern[0] = cs.b;
    h.quatern[1] = cs.c;
    h.quatern[2] = cs.d;
    h.pixdim[0] = cs.qfac;
    h.qoffset[0] = -90;
    h.qoffset[1] = 126;
    h.qoffset[2] = -72;
    const fs::path p = file("q.nii", h.bytes() + int16_data(h));
    expect_geometry(p, h, false, true);
    const GridGeometry g = read_volume(p).geometry();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(g.spacing[a], h.pixdim[a + 1], 1e-6);
    EXPECT_NEAR(glm::determinant(g.axes), cs.qfac, 1e-12);
  }
}

TEST_F(Nifti, SformWinsOverAFlippedQform) {
  Header h;
  h.qform_code = 1;
  h.pixdim[0] = -1;  // VTK reverses the slices and flips its sform to match
  h.sform_code = 1;
  const float rows[3][4] = {{0.5f, 0, 0, 1}, {0, 0.75f, 0, 2}, {0, 0, 2, 3}};
  std::memcpy(h.srow, rows, sizeof rows);
  const fs::path p = file("both.nii", h.bytes() + int16_data(h));
  expect_geometry(p, h, true, false);
  EXPECT_TRUE(read_volume(p).geometry().axis_aligned());

  // A proper qform and a mirroring sform: VTK keeps the slices, its sform mirrors.
  Header m;
  m.qform_code = 1;
  m.sform_code = 1;
  const float mirror[3][4] = {{-0.5f, 0, 0, 1}, {0, 0.75f, 0, 2}, {0, 0, 2, 3}};
  std::memcpy(m.srow, mirror, sizeof mirror);
  expect_geometry(file("mirror.nii", m.bytes() + int16_data(m)), m, true, false);
}

TEST_F(Nifti, NoTransformScalingByteOrderUnitsAndGzip) {
  Header h;  // neither qform nor sform: index times pixdim
  expect_geometry(file("plain.nii", h.bytes() + int16_data(h)), h, false, false);

  Header s;
  s.scl_slope = 2;
  s.scl_inter = -1000;
  VolumeInfo info;
  const DenseVolume v = read_volume(file("ct.nii", s.bytes() + int16_data(s)), {}, &info);
  for (std::size_t n = 0; n < v.size(); ++n) ASSERT_EQ(v.data()[n], 2 * stored_value(n) - 1000) << n;
  EXPECT_EQ(info.rescale_slope, 2.0);
  EXPECT_EQ(info.rescale_intercept, -1000.0);
  // Scaled beyond float's range: infinity with its sign.
  Header huge;
  huge.scl_slope = 1e37f;
  const DenseVolume hv = read_volume(file("huge.nii", huge.bytes() + int16_data(huge)));
  for (std::size_t n = 0; n < hv.size(); ++n) {
    const double exact = 1e37 * double(stored_value(n));
    if (std::abs(exact) > double(std::numeric_limits<float>::max())) ASSERT_TRUE(std::isinf(hv.data()[n]) && (hv.data()[n] > 0) == (exact > 0)) << n;
  }
  Header zero;
  zero.scl_slope = 0;
  zero.scl_inter = 55;  // ignored: a slope of 0 means no scaling
  EXPECT_EQ(read_volume(file("zero.nii", zero.bytes() + int16_data(zero)), {}, &info).data()[5], stored_value(5));
  EXPECT_EQ(info.rescale_slope, 1.0);
  EXPECT_EQ(info.rescale_intercept, 0.0);

  Header big;
  big.order = std::endian::big;
  big.sform_code = 1;
  const float rows[3][4] = {{0, 0.5f, 0, 1}, {-0.75f, 0, 0, 2}, {0, 0, 2, 3}};
  std::memcpy(big.srow, rows, sizeof rows);
  expect_geometry(file("big.nii", big.bytes() + int16_data(big)), big, true, false);

  Header metres;
  metres.xyzt_units = 1 | 8;  // metres, seconds
  metres.qform_code = 1;
  metres.qoffset[0] = 0.25f;
  const GridGeometry g = read_volume(file("m.nii", metres.bytes() + int16_data(metres))).geometry();
  EXPECT_NEAR(g.spacing.x, 500.0, 1e-9);
  EXPECT_NEAR(g.spacing.z, 2000.0, 1e-9);
  EXPECT_NEAR(g.origin.x, 250.0, 1e-9);

  Header gz;
  gz.sform_code = 1;
  const float grows[3][4] = {{0, 0, -2, 10}, {-0.5f, 0, 0, 20}, {0, 0.75f, 0, 30}};
  std::memcpy(gz.srow, grows, sizeof grows);
  expect_geometry(file("g.nii.gz", gzip(gz.bytes() + int16_data(gz))), gz, true, false);

  Header two;
  two.dim[0] = 2;
  two.dim[3] = 7;  // beyond dim[0]: ignored
  const DenseVolume t = read_volume(file("2d.nii", two.bytes() + int16_data(two)));
  EXPECT_EQ(t.dims(), (Index3{4, 3, 1}));
  EXPECT_EQ(t.at(3, 2, 0), stored_value(11));
}

// The standard asks for a vox_offset that is a multiple of 16; one that is
// not still says plainly where the data starts (nifti1_io reads it too), so
// it is read, with a note.
TEST_F(Nifti, AnOffsetNotAMultipleOf16IsReadWithANote) {
  Header h;
  h.vox_offset = 357;
  const Bytes data = int16_data(h);
  VolumeInfo info;
  const DenseVolume v = read_volume(file("odd.nii", h.bytes() + Bytes(5, '\x7f') + data), {}, &info);
  for (std::size_t n = 0; n < v.size(); ++n) ASSERT_EQ(v.data()[n], stored_value(n)) << n;
  bool noted = false;
  for (const std::string& n : info.notes) noted |= n == "vox_offset 357 is not a multiple of 16, as the standard asks";
  EXPECT_TRUE(noted);
}

TEST_F(Nifti, ShearedSformDropsTheOrientation) {
  Header h;
  h.sform_code = 1;
  const float rows[3][4] = {{1, 1, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  std::memcpy(h.srow, rows, sizeof rows);
  VolumeInfo info;
  const DenseVolume v = read_volume(file("shear.nii", h.bytes() + int16_data(h)), {}, &info);
  EXPECT_TRUE(v.geometry().axis_aligned());
  EXPECT_NEAR(v.geometry().spacing.y, std::sqrt(2.0), 1e-15);
  bool noted = false;
  for (const std::string& n : info.notes) noted |= n.find("not orthogonal") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST_F(Nifti, BadFiles) {
  const Header ok;
  const Bytes data = int16_data(ok);
  auto with = [&](auto change) {
    Header h;
    change(h);
    return h.bytes() + data;
  };
  expect_error(path("missing.nii"), "no such file");
  expect_error(file("empty.nii", ""), "empty file");
  expect_error(file("short.nii", ok.bytes().substr(0, 100)), "truncated header: 100 bytes, a NIfTI-1 header has 348");
  expect_error(file("text.nii", Bytes(400, 'x')), "not a NIfTI-1 file (sizeof_hdr is");
  expect_error(file("v2.nii", with([](Header& h) { h.sizeof_hdr = 540; })), "NIfTI-2 files are not supported");
  expect_error(file("pair.nii", with([](Header& h) { h.magic = std::string("ni1\0", 4); })), "magic 'ni1'");
  expect_error(file("analyze.nii", with([](Header& h) { h.magic = std::string(4, '\0'); })), "no NIfTI-1 magic 'n+1'");
  expect_error(file("ndim.nii", with([](Header& h) { h.dim[0] = 0; })), "dim[0] = 0 is not 1 to 7");
  expect_error(file("zero.nii", with([](Header& h) { h.dim[2] = 0; })), "dim[2] = 0 (sizes must be at least 1)");
  expect_error(file("neg.nii", with([](Header& h) { h.dim[1] = -4; })), "dim[1] = -4");
  expect_error(file("4d.nii", with([](Header& h) { h.dim[0] = 4; h.dim[4] = 5; })), "dim[4] = 5: 4-D data is not supported");
  expect_error(file("huge.nii", with([](Header& h) { h.dim[1] = h.dim[2] = h.dim[3] = 32767; })),
               "dim[1..3]: 32767 x 32767 x 32767 is more than 2^36 samples");
  // 2048^3 int16 samples (16 GiB) claimed by a small file: refused before anything is allocated.
  expect_error(file("claim.nii", with([](Header& h) { h.dim[1] = h.dim[2] = h.dim[3] = 2048; })),
               "expected 17179869184 bytes of data after offset 352, found 48");
  expect_error(file("claim.nii.gz", gzip(with([](Header& h) { h.dim[1] = h.dim[2] = h.dim[3] = 2048; }))),
               "expected 17179869184 bytes of data after offset 352, the gzip data holds 48");
  expect_error(file("type.nii", with([](Header& h) { h.datatype = 99; })), "unknown datatype 99");
  expect_error(file("complex.nii", with([](Header& h) { h.datatype = 32; h.bitpix = 64; })), "datatype complex64 is not supported");
  expect_error(file("rgb.nii", with([](Header& h) { h.datatype = 128; h.bitpix = 24; })), "datatype RGB24 is not supported");
  expect_error(file("bitpix.nii", with([](Header& h) { h.bitpix = 8; })), "bitpix 8 does not match datatype int16");
  expect_error(file("offset.nii", with([](Header& h) { h.vox_offset = 100; })), "vox_offset 100");
  expect_error(file("offnan.nii", with([](Header& h) { h.vox_offset = std::nanf(""); })), "vox_offset nan");
  expect_error(file("offfrac.nii", with([](Header& h) { h.vox_offset = 352.5f; })), "vox_offset 352.5");
  // Inside the header or its extension flag (bytes 348..351).
  for (float inside : {348.0f, 349.0f, 351.0f}) {
    expect_error(file("inside.nii", with([&](Header& h) { h.vox_offset = inside; })),
                 "vox_offset " + std::to_string(int(inside)) + " (a single-file NIfTI-1's data starts at a whole byte at or after 352");
  }
  expect_error(file("scolinear.nii", with([](Header& h) {
                 h.sform_code = 1;
                 h.srow[0][0] = h.srow[0][1] = 1;  // columns 0 and 1 both along x
                 h.srow[2][2] = 1;
               })),
               "the sform (srow): singular axes (axes 0 and 1 are (nearly) parallel)");
  expect_error(file("trunc.nii", ok.bytes() + data.substr(0, 30)), "expected 48 bytes of data after offset 352, found 30");
  expect_error(file("pixdim.nii", with([](Header& h) { h.pixdim[2] = 0; })), "pixdim[2] = 0 (voxel sizes must be positive)");
  expect_error(file("qnan.nii", with([](Header& h) { h.qform_code = 1; h.qoffset[1] = std::nanf(""); })), "the qform is not finite");
  expect_error(file("snan.nii", with([](Header& h) { h.sform_code = 1; h.srow[0][0] = INFINITY; })), "the sform (srow) is not finite");
  expect_error(file("szero.nii", with([](Header& h) { h.sform_code = 1; })), "zero column 0");
  expect_error(file("inter.nii", with([](Header& h) { h.scl_slope = 1; h.scl_inter = INFINITY; })), "scl_inter inf is not finite");
  // Wrong byte order: sizeof_hdr little-endian, the rest big-endian.
  Header mixed;
  mixed.order = std::endian::big;
  Bytes m = mixed.bytes();
  m.replace(0, 4, bytes_of(std::vector<std::int32_t>{348}, std::endian::little));
  expect_error(file("endian.nii", m + data), "dim[0] = 768 is not 1 to 7 (a wrong byte order?)");

  // gzip: corrupt, cut short, holding too little.
  const Bytes gz = gzip(ok.bytes() + data);
  Bytes corrupt = gz;
  for (std::size_t n = 12; n + 8 < corrupt.size(); ++n) corrupt[n] = char(~corrupt[n]);
  expect_error(file("corrupt.nii.gz", corrupt), "corrupt gzip data");
  expect_error(file("cut.nii.gz", gz.substr(0, gz.size() - 30)), "the gzip data holds");
  expect_error(file("cuthead.nii.gz", gz.substr(0, 20)), "truncated header");
  expect_error(file("less.nii.gz", gzip(ok.bytes() + data.substr(0, 40))), "expected 48 bytes of data after offset 352, the gzip data holds 40");
  Bytes crc = gz;
  crc[crc.size() - 6] = char(~crc[crc.size() - 6]);  // the CRC-32 of the data
  expect_error(file("crc.nii.gz", crc), "corrupt gzip data (incorrect data check)");
}

TEST_F(Nifti, DamagedFilesOnlyEverThrowInputError) {
  Header h;
  h.qform_code = 1;
  h.quatern[2] = 0.3f;
  h.pixdim[0] = -1;
  h.sform_code = 1;
  const float rows[3][4] = {{0, 0, -2, 10}, {-0.5f, 0, 0, 20}, {0, 0.75f, 0, 30}};
  std::memcpy(h.srow, rows, sizeof rows);
  expect_damage_is_input_error(file("valid.nii", h.bytes() + int16_data(h)), 400, 9);
  expect_damage_is_input_error(file("valid.nii.gz", gzip(h.bytes() + int16_data(h))), 400, 10);
}

}  // namespace
}  // namespace isomesh::test
