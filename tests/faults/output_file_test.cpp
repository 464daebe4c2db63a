// The output policy (output_file.h) and every writer on top of it: a write
// that fails at any byte is a WriteError naming the target and the reason,
// leaves nothing under a temporary name and the old target untouched; the
// bytes are the same into memory and into a file; in-place targets (FIFO,
// device), links, inputs, long names and permissions.
#include "isomesh/io/output_file.h"

#include "isomesh/core/error.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/image_writer.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/nrrd.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"
#include "../io/scratch_folder.h"
#include "file_bytes.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <functional>
#include <thread>

using namespace isomesh;
using isomesh::test::ScratchFolder;
namespace fs = std::filesystem;
using isomesh::test::put_file;
using isomesh::test::slurp;

namespace {

IndexedMesh sphere_mesh() {
  const Scene s = builtin_scene("sphere");
  return extract_isosurface(voxelize(*s.field, s.bounds, {20, 0.0}), s.iso, MeshMethod::mc);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct ClearFault {
  ~ClearFault() { detail::inject_write_fault(-1, 0); }
};

// One output kind: its extension and how to write it to a path.
struct Writer {
  std::string name, extension;
  std::function<void(const fs::path&)> write;
  bool same_bytes_each_time = true;  // OpenVDB writes a fresh UUID into every file
};

std::vector<Writer> every_writer() {
  static const IndexedMesh mesh = sphere_mesh();
  const Scene s = builtin_scene("sphere");
  static const DenseVolume volume = voxelize(*s.field, s.bounds, {12, 0.0});
  std::vector<Writer> w;
  for (const char* ext : {".ply", ".stl", ".obj", ".off", ".vtp"})
    for (bool ascii : {false, true}) {
      if (ascii && std::string(ext) != ".ply" && std::string(ext) != ".stl" && std::string(ext) != ".vtp") continue;
      w.push_back({std::string(ext + 1) + (ascii ? " ascii" : ""), ext, [ascii](const fs::path& p) {
                     MeshWriteOptions o;
                     o.ascii = ascii;
                     write_mesh(p, mesh, o);
                   }});
    }
  ColorImage image(7, 5);
  for (std::size_t i = 0; i < image.size(); ++i) image.data()[i] = glm::vec4(float(i % 7) / 7.0f, 0.5f, 0.25f, 1.0f);
  w.push_back({"png", ".png", [image](const fs::path& p) { write_png(p, image); }});
  w.push_back({"pfm", ".pfm", [image](const fs::path& p) { write_pfm(p, image); }});
  w.push_back({"nrrd", ".nrrd", [](const fs::path& p) { write_nrrd(p, volume); }});
  w.push_back({"nrrd gzip", ".nrrd", [](const fs::path& p) { write_nrrd(p, volume, NrrdEncoding::gzip); }});
  w.push_back({"vdb", ".vdb", [](const fs::path& p) { write_openvdb(p, volume); }, false});
  w.push_back({"bytes", ".txt", [](const fs::path& p) { write_output(p, std::string(3000, 'x')); }});
  return w;
}

}  // namespace

TEST(OutputFile, AWriteFailingAtAnyByteLeavesTheOldTargetAndNoTemporary) {
  ClearFault clear;
  for (const Writer& w : every_writer()) {
    SCOPED_TRACE(w.name);
    ScratchFolder dir("faults");
    const fs::path target = dir.dir() / ("out" + w.extension);
    w.write(target);
    const std::string good = slurp(target);
    ASSERT_GT(good.size(), 20u);
    const std::int64_t size = std::int64_t(good.size());
    // The first byte, inside the header, the middle, the last byte; and the
    // whole file exactly (which must succeed).
    for (std::int64_t n : {std::int64_t(0), std::int64_t(1), std::int64_t(11), size / 2, size - 1, size}) {
      SCOPED_TRACE("fault after " + std::to_string(n) + " of " + std::to_string(size) + " bytes");
      put_file(target, "old contents");
      detail::inject_write_fault(n, ENOSPC);
      if (n == size) {
        EXPECT_NO_THROW(w.write(target));
        if (w.same_bytes_each_time) EXPECT_TRUE(slurp(target) == good);
        else EXPECT_EQ(slurp(target).size(), good.size());
      } else {
        try {
          w.write(target);
          ADD_FAILURE() << "no error";
        } catch (const WriteError& e) {
          const std::string msg = e.what();
          EXPECT_EQ(msg, target.string() + ": cannot write (" + std::strerror(ENOSPC) + ")");
        }
        EXPECT_EQ(slurp(target), "old contents");
      }
      detail::inject_write_fault(-1, 0);
      EXPECT_EQ(names_in(dir.dir()), std::vector<std::string>{target.filename().string()});
    }
  }
}

TEST(OutputFile, EveryReasonReachesTheMessage) {
  ClearFault clear;
  ScratchFolder dir("reasons");
  for (int error : {ENOSPC, EFBIG, EIO, EDQUOT}) {
    detail::inject_write_fault(100, error);
    try {
      write_output(dir.dir() / "r.txt", std::string(5000, 'r'));
      ADD_FAILURE() << "no error";
    } catch (const WriteError& e) {
      EXPECT_NE(std::string(e.what()).find(std::strerror(error)), std::string::npos) << e.what();
    }
  }
  detail::inject_write_fault(-1, 0);
  EXPECT_TRUE(names_in(dir.dir()).empty());
}

TEST(OutputFile, MeshBytesInMemoryAndInAFileAreTheSame) {
  const IndexedMesh mesh = sphere_mesh();
  ScratchFolder dir("same");
  for (MeshFormat f : {MeshFormat::ply, MeshFormat::stl, MeshFormat::obj, MeshFormat::off, MeshFormat::vtp}) {
    StringSink sink;
    write_mesh(sink, f, mesh);
    const fs::path p = dir.dir() / "m.bin";
    MeshWriteOptions o;
    o.format = f;
    write_mesh(p, mesh, o);
    EXPECT_TRUE(slurp(p) == sink.bytes()) << int(f);
  }
}

TEST(OutputFile, EveryFormatReadsBackThroughOpenMesh) {
  const IndexedMesh mesh = sphere_mesh();
  ScratchFolder dir("readback");
  for (const char* ext : {"ply", "stl", "obj", "off"})
    for (bool ascii : {false, true}) {
      SCOPED_TRACE(std::string(ext) + (ascii ? " ascii" : ""));
      const fs::path p = dir.dir() / (std::string("m.") + ext);
      MeshWriteOptions o;
      o.ascii = ascii;
      write_mesh(p, mesh, o);
      TriMesh back;
      OpenMesh::IO::Options ropt;
      if (std::string(ext) == "ply" || std::string(ext) == "obj") ropt += OpenMesh::IO::Options::VertexNormal;
      back.request_vertex_normals();
      ASSERT_TRUE(OpenMesh::IO::read_mesh(back, p.string(), ropt));
      // STL has no shared vertices: OpenMesh merges equal positions back, which
      // gives the same count for this closed manifold mesh.
      EXPECT_EQ(back.n_vertices(), mesh.positions.size());
      EXPECT_EQ(back.n_faces(), mesh.triangles.size());
      if (std::string(ext) == "stl") continue;
      // OpenMesh's readers parse text as float: float precision either way.
      double worst = 0.0;
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const auto& q = back.point(OpenMesh::VertexHandle(int(v)));
        for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(q[a] - mesh.positions[v][a]));
      }
      EXPECT_LE(worst, 1e-7);
      std::size_t f = 0;
      for (const auto fh : back.faces()) {
        std::array<int, 3> got{};
        int c = 0;
        for (const auto vh : fh.vertices()) got[std::size_t(c++)] = vh.idx();
        const Triangle& want = mesh.triangles[f++];
        // Same cyclic order (orientation kept), any starting corner.
        bool same = false;
        for (int r = 0; r < 3; ++r)
          same |= got[0] == int(want[std::size_t(r)]) && got[1] == int(want[std::size_t((r + 1) % 3)]) &&
                  got[2] == int(want[std::size_t((r + 2) % 3)]);
        if (!same) {
          ADD_FAILURE() << "face " << f - 1;
          break;
        }
      }
    }
}

TEST(OutputFile, AnInputFileIsNeverReplaced) {
  ScratchFolder dir("inputs");
  const fs::path in = dir.dir() / "scan.nrrd", link = dir.dir() / "link.nrrd", hard = dir.dir() / "hard.nrrd";
  put_file(in, "the input");
  fs::create_symlink(in, link);
  fs::create_hard_link(in, hard);
  note_input_file(in);
  for (const fs::path& p : {in, link, hard}) {
    EXPECT_THROW(check_output(p), OutputError) << p;
    EXPECT_THROW(write_output(p, "x"), OutputError) << p;
  }
  EXPECT_EQ(slurp(in), "the input");
  // A different file of the same name elsewhere is fine.
  const fs::path other = dir.dir() / "other" / "scan.nrrd";
  fs::create_directories(other.parent_path());
  EXPECT_NO_THROW(write_output(other, "y"));
  detail::forget_input_files();
}

TEST(OutputFile, ALinkKeepsPointingAtTheReplacedFile) {
  ScratchFolder dir("links");
  const fs::path real = dir.dir() / "real.txt", link = dir.dir() / "link.txt";
  put_file(real, "old");
  fs::create_symlink("real.txt", link);
  write_output(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(real), "new");
}

TEST(OutputFile, DevicesAndFifosAreWrittenInPlace) {
  write_output("/dev/null", std::string(1 << 20, 'z'));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(written_in_place("/dev/null"));
  EXPECT_TRUE(written_in_place("-"));

  ScratchFolder dir("fifo");
  const fs::path fifo = dir.dir() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  const std::string sent(3 << 20, 'q');
  write_output(fifo, sent);
  reader.join();
  EXPECT_EQ(received, sent);
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // /dev/full: the error is the device's, reported like any other write.
  try {
    write_output("/dev/full", std::string(1 << 21, 'f'));
    ADD_FAILURE() << "no error";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOSPC)), std::string::npos) << e.what();
  }
}

TEST(OutputFile, NamesAtTheFileSystemsLimitWork) {
  ScratchFolder dir("long");
  const std::string name = std::string(251, 'n') + ".ply";  // 255 bytes, NAME_MAX
  write_mesh(dir.dir() / name, sphere_mesh());
  EXPECT_EQ(names_in(dir.dir()), std::vector<std::string>{name});
}

TEST(OutputFile, AReplacedFileKeepsItsPermissions) {
  ScratchFolder dir("mode");
  const fs::path p = dir.dir() / "private.txt";
  put_file(p, "old");
  ASSERT_EQ(::chmod(p.c_str(), 0600), 0);
  write_output(p, "new");
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(OutputFile, FoldersAndMissingFoldersAreOutputErrors) {
  ScratchFolder dir("folders");
  EXPECT_THROW(check_output(dir.dir()), OutputError);
  EXPECT_THROW(check_output(dir.dir() / "missing" / "x.ply"), OutputError);
  EXPECT_THROW(check_output(""), OutputError);
  try {
    check_output(dir.dir() / "missing" / "x.ply");
  } catch (const WriteError&) {
    ADD_FAILURE() << "a missing folder is the user's error (exit 2), not a failed write";
  } catch (const OutputError&) {
  }
}

TEST(OutputFile, AnUncommittedOutputLeavesNothing) {
  ScratchFolder dir("uncommitted");
  put_file(dir.dir() / "t.txt", "old");
  {
    OutputFile out(dir.dir() / "t.txt");
    out.write(std::string(5 << 20, 'a'));  // past the buffer: bytes reach the temporary file
    EXPECT_EQ(names_in(dir.dir()).size(), 2u);
  }
  EXPECT_EQ(names_in(dir.dir()), std::vector<std::string>{"t.txt"});
  EXPECT_EQ(slurp(dir.dir() / "t.txt"), "old");
}

// A child process stopped by a signal while it writes: the temporary file
// goes, the target stays as it was, one line, exit code 128 + N.
TEST(OutputFile, AnInterruptRemovesTheTemporaryFile) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    ScratchFolder dir("interrupt");
    const fs::path target = dir.dir() / "t.txt", err = dir.dir() / "err.txt";
    put_file(target, "old");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      ::dup2(fd, 2);
      install_interrupt_cleanup();
      OutputFile out(target);
      out.write(std::string(4 << 20, 'a'));
      ::write(ready[1], "r", 1);
      for (;;) ::pause();
    }
    char c = 0;
    ASSERT_EQ(::read(ready[0], &c, 1), 1);
    ::close(ready[0]);
    ::close(ready[1]);
    EXPECT_EQ(names_in(dir.dir()).size(), 3u);  // target, stderr, the temporary file
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    const std::string line = slurp(err);
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
    EXPECT_NE(line.find("interrupted"), std::string::npos) << line;
    // (Which of its two endings depends on what this test process committed before the fork.)
    EXPECT_EQ(names_in(dir.dir()), (std::vector<std::string>{"err.txt", "t.txt"}));
    EXPECT_EQ(slurp(target), "old");
  }
}
