// Mesh import through assimp: the same cube in several formats placed by scale and pose, node
// transforms of Collada applied, z kept up, objects named after their nodes, the shared desk,
// repairs reported as warnings, and every kind of unusable file refused with an InputError
// naming the file.

#include "rrsim/import/mesh_import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "mesh_files.hpp"
#include "rrsim/import/input_error.hpp"

namespace rrsim {
namespace {

namespace fs = std::filesystem;
using test::SoupMesh;

const fs::path kShared = RRSIM_SHARED_DIR;

class MeshImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rrsim_mesh_import_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    test::write_text(file, text);
    return file;
  }

  fs::path dir_;
};

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
};

Box bounds(const TriangleMesh& mesh) {
  Box b;
  for (const Vec3& v : mesh.vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

Box bounds(const ImportedMesh& imported) {
  Box b;
  for (const MeshObject& o : imported.objects) {
    const Box ob = bounds(o.mesh);
    b.lo = b.lo.cwiseMin(ob.lo);
    b.hi = b.hi.cwiseMax(ob.hi);
  }
  return b;
}

// Volume enclosed by the triangles (divergence theorem); positive when oriented outward.
double signed_volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

// Every vertex of `mesh` is the image of a vertex of `expected` under X, and every vertex of
// `expected` has an image in `mesh`.
void expect_same_vertices(const TriangleMesh& mesh, const SoupMesh& expected, const Eigen::Affine3d& X,
                          double tol = 1e-6) {
  std::vector<Vec3> images;
  for (const auto& v : expected.vertices) images.push_back(X * v);
  auto near_any = [tol](const Vec3& p, const std::vector<Vec3>& set) {
    return std::any_of(set.begin(), set.end(), [&](const Vec3& q) { return (p - q).norm() < tol; });
  };
  for (const Vec3& v : mesh.vertices) EXPECT_TRUE(near_any(v, images)) << "unexpected vertex " << v.transpose();
  for (const Vec3& v : images) EXPECT_TRUE(near_any(v, mesh.vertices)) << "missing vertex " << v.transpose();
}

bool has_warning(const ImportedMesh& m, const std::string& text) {
  return std::any_of(m.warnings.begin(), m.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

std::string refusal(const fs::path& file, const MeshImportOptions& options = {}) {
  try {
    import_mesh(file, options);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.field(), "file");
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << file << " was not refused";
  return {};
}

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Vec3(0.4, -1.5, 2.0);
  return X;
}

TEST_F(MeshImportTest, AsciiStlCubeIsScaledThenPosed) {
  const SoupMesh cube = test::unit_cube();
  MeshImportOptions options;
  options.scale = 0.25;
  options.pose = some_pose();
  const ImportedMesh m = import_mesh(write("cube.stl", test::stl_ascii(cube)), options);
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].mesh.vertices.size(), 8u);  // corners joined
  EXPECT_EQ(m.objects[0].mesh.triangles.size(), 12u);
  expect_same_vertices(m.objects[0].mesh, cube, options.pose * Eigen::Scaling(0.25));
  EXPECT_NEAR(signed_volume(m.objects[0].mesh), std::pow(0.25, 3), 1e-9);
}

TEST_F(MeshImportTest, BinaryStlCornersAreJoinedDespiteFacetNormals) {
  const SoupMesh cube = test::box_mesh(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  const ImportedMesh m = import_mesh(write("cube_bin.stl", test::stl_binary(cube)));
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].mesh.vertices.size(), 8u);
  EXPECT_EQ(m.objects[0].mesh.triangles.size(), 12u);
  expect_same_vertices(m.objects[0].mesh, cube, Eigen::Affine3d::Identity());
  EXPECT_NEAR(signed_volume(m.objects[0].mesh), 2.0 * 4.0 * 6.0, 1e-9);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST_F(MeshImportTest, ObjObjectsKeepTheirNames) {
  const SoupMesh a = test::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const SoupMesh b = test::box_mesh(Vec3(2, 0, 0), Vec3(3, 1, 4));
  int offset = 1;
  std::string text = test::obj_object(a, "table", offset);
  text += test::obj_object(b, "lamp", offset);
  const ImportedMesh m = import_mesh(write("two.obj", text));
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.objects[0].name, "table");
  EXPECT_EQ(m.objects[1].name, "lamp");
  expect_same_vertices(m.objects[0].mesh, a, Eigen::Affine3d::Identity());
  expect_same_vertices(m.objects[1].mesh, b, Eigen::Affine3d::Identity());
}

TEST_F(MeshImportTest, PlyAndOffCubes) {
  const SoupMesh cube = test::box_mesh(Vec3(0, 0, 0), Vec3(2, 1, 0.5));
  for (const fs::path& file : {write("cube.ply", test::ply_ascii(cube)), write("cube.off", test::off_text(cube))}) {
    SCOPED_TRACE(file.string());
    const ImportedMesh m = import_mesh(file);
    ASSERT_EQ(m.objects.size(), 1u);
    EXPECT_EQ(m.objects[0].mesh.triangles.size(), 12u);
    expect_same_vertices(m.objects[0].mesh, cube, Eigen::Affine3d::Identity());
    EXPECT_NEAR(signed_volume(m.objects[0].mesh), 1.0, 1e-9);
  }
}

// Node matrices compose with the scene's scale and pose; a Z_UP file keeps its z up.
TEST_F(MeshImportTest, ColladaNodeTransformsAndZUp) {
  const SoupMesh a = test::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 2));
  const SoupMesh b = test::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  Eigen::Affine3d Xa = Eigen::Affine3d::Identity();
  Xa.translation() = Vec3(5, 0, 1);
  Eigen::Affine3d Xb = Eigen::Affine3d::Identity();
  Xb.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // exact in the file below
  Xb.linear() = Xb.linear().array().round().matrix();
  Xb.translation() = Vec3(0, 3, 0);
  const std::string text =
      test::collada({{"pillar", a, "1 0 0 5 0 1 0 0 0 0 1 1 0 0 0 1"}, {"crate", b, "1 0 0 0 0 0 -1 3 0 1 0 0 0 0 0 1"}},
                    "Z_UP");
  MeshImportOptions options;
  options.scale = 0.5;
  options.pose = some_pose();
  const ImportedMesh m = import_mesh(write("nodes.dae", text), options);
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.objects[0].name, "pillar");
  EXPECT_EQ(m.objects[1].name, "crate");
  const Eigen::Affine3d X_WF = options.pose * Eigen::Scaling(0.5);
  expect_same_vertices(m.objects[0].mesh, a, X_WF * Xa);
  expect_same_vertices(m.objects[1].mesh, b, X_WF * Xb);

  const ImportedMesh plain = import_mesh(write("nodes.dae", text));
  const Box box = bounds(plain.objects[0].mesh);
  EXPECT_NEAR(box.lo.z(), 1.0, 1e-9);  // the pillar stands 2 high on z = 1
  EXPECT_NEAR(box.hi.z(), 3.0, 1e-9);
}

// A Y_UP file's up axis becomes z: its tall y extent stands along z.
TEST_F(MeshImportTest, ColladaYUpBecomesZUp) {
  const SoupMesh tall = test::box_mesh(Vec3(0, 0, 0), Vec3(1, 3, 2));
  const ImportedMesh m = import_mesh(write("yup.dae", test::collada({{"tower", tall}}, "Y_UP")));
  ASSERT_EQ(m.objects.size(), 1u);
  const Box box = bounds(m.objects[0].mesh);
  EXPECT_NEAR(box.lo.z(), 0.0, 1e-9);
  EXPECT_NEAR(box.hi.z(), 3.0, 1e-9);  // file y
  EXPECT_NEAR(box.lo.y(), -2.0, 1e-9);  // file z, now -y (right-handed)
  EXPECT_NEAR(box.hi.x(), 1.0, 1e-9);
  EXPECT_GT(signed_volume(m.objects[0].mesh), 0.0);
}

// assimp applies a Collada file's own <unit>: its coordinates arrive in metres, and the scene's
// scale comes on top.
TEST_F(MeshImportTest, ColladaUnitIsApplied) {
  std::string text = test::collada({{"box", test::unit_cube()}}, "Z_UP");
  text.replace(text.find("meter=\"1\""), 9, "meter=\"0.01\"");
  MeshImportOptions options;
  options.scale = 2.0;
  const ImportedMesh m = import_mesh(write("centimetres.dae", text), options);
  ASSERT_EQ(m.objects.size(), 1u);
  expect_same_vertices(m.objects[0].mesh, test::unit_cube(), Eigen::Affine3d(Eigen::Scaling(0.02)), 1e-9);
}

TEST_F(MeshImportTest, SharedDeskHasFourObjectsInItsBox) {
  MeshImportOptions options;
  options.scale = 0.001;
  const ImportedMesh m = import_mesh(kShared / "meshes" / "desk.obj", options);
  std::vector<std::string> names;
  for (const MeshObject& o : m.objects) names.push_back(o.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"books", "desk", "glue_stick", "stapler"}));
  const Box box = bounds(m);
  EXPECT_NEAR(box.lo.x(), -0.1, 1e-6);
  EXPECT_NEAR(box.hi.x(), 1.0, 1e-6);
  EXPECT_NEAR(box.lo.y(), -0.4, 1e-6);
  EXPECT_NEAR(box.hi.y(), 0.4, 1e-6);
  EXPECT_NEAR(box.lo.z(), -0.03, 1e-6);
  EXPECT_NEAR(box.hi.z(), 0.2, 1e-6);
}

std::string obj_of(const SoupMesh& m, const std::string& extra = {}) {
  int offset = 1;
  return test::obj_object(m, "part", offset) + extra;
}

TEST_F(MeshImportTest, InwardCubeIsTurnedOutward) {
  SoupMesh cube = test::unit_cube();
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  const ImportedMesh m = import_mesh(write("inward.obj", obj_of(cube)));
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_NEAR(signed_volume(m.objects[0].mesh), 1.0, 1e-12);
  EXPECT_TRUE(has_warning(m, "object 'part': 12 triangles reoriented"));
}

TEST_F(MeshImportTest, TwoFlippedTrianglesAreReoriented) {
  SoupMesh cube = test::unit_cube();
  std::swap(cube.triangles[3][1], cube.triangles[3][2]);
  std::swap(cube.triangles[8][1], cube.triangles[8][2]);
  const ImportedMesh m = import_mesh(write("flipped.obj", obj_of(cube)));
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].mesh.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(m.objects[0].mesh), 1.0, 1e-12);
  EXPECT_TRUE(has_warning(m, "2 triangles reoriented"));
  EXPECT_FALSE(has_warning(m, "open mesh"));
}

TEST_F(MeshImportTest, OpenBoxGivesAWarning) {
  SoupMesh box = test::unit_cube();
  box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);  // the top
  const ImportedMesh m = import_mesh(write("open.obj", obj_of(box)));
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].mesh.triangles.size(), 10u);
  EXPECT_TRUE(has_warning(m, "object 'part': open mesh (4 border edges)"));
}

// A triangle with a repeated corner and one with collinear corners are removed; the cube stays closed.
TEST_F(MeshImportTest, DegenerateTrianglesAreRemovedWithAWarning) {
  const ImportedMesh m = import_mesh(write("degenerate.obj", obj_of(test::unit_cube(), "v 0.5 0 0\nf 1 9 2\nf 1 1 2\n")));
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].mesh.triangles.size(), 12u);
  EXPECT_EQ(m.objects[0].mesh.vertices.size(), 8u);
  EXPECT_NEAR(signed_volume(m.objects[0].mesh), 1.0, 1e-12);
  EXPECT_TRUE(has_warning(m, "degenerate triangles removed")) << (m.warnings.empty() ? "" : m.warnings.front());
  EXPECT_FALSE(has_warning(m, "open mesh"));
}

TEST_F(MeshImportTest, MissingFileIsRefused) {
  EXPECT_NE(refusal(dir_ / "nothing.stl").find("no such file"), std::string::npos);
}

TEST_F(MeshImportTest, UnknownFormatIsRefused) {
  refusal(write("noise.xyzq", "this is not a mesh at all\n"));
}

TEST_F(MeshImportTest, FileWithoutTrianglesIsRefused) {
  const std::string what = refusal(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n"));
  EXPECT_NE(what.find("no triangles"), std::string::npos) << what;
}

TEST_F(MeshImportTest, NonFiniteCoordinateIsRefused) {
  const std::string what =
      refusal(write("huge.stl", "solid x\nfacet normal 0 0 0\nouter loop\nvertex 1e300 0 0\nvertex 0 1 0\n"
                                "vertex 0 0 1\nendloop\nendfacet\nendsolid x\n"));
  EXPECT_NE(what.find("not finite"), std::string::npos) << what;
}

TEST_F(MeshImportTest, MoreTrianglesThanTheCapAreRefused) {
  MeshImportOptions options;
  options.max_triangles = 11;
  const std::string what = refusal(write("cube.obj", [] {
                                     int offset = 1;
                                     return test::obj_object(test::unit_cube(), "cube", offset);
                                   }()),
                                   options);
  EXPECT_NE(what.find("cap of 11"), std::string::npos) << what;
}

// A binary STL whose header claims 100 million triangles is refused from its size alone.
TEST_F(MeshImportTest, TruncatedBinaryStlHeaderIsRefusedBeforeReading) {
  const std::string text = test::stl_binary(test::unit_cube(), 100'000'000).substr(0, 84 + 50);
  std::string no_solid = text;
  no_solid.replace(0, 5, "model");
  const std::string what = refusal(write("liar.stl", no_solid));
  EXPECT_NE(what.find("100000000"), std::string::npos) << what;
  EXPECT_NE(what.find("134 bytes"), std::string::npos) << what;
}

TEST_F(MeshImportTest, BinaryStlOverTheCapIsRefusedFromItsHeader) {
  MeshImportOptions options;
  options.max_triangles = 5;
  const std::string what = refusal(write("cube.stl", test::stl_binary(test::unit_cube())), options);
  EXPECT_NE(what.find("declares 12 triangles"), std::string::npos) << what;
}

// A file larger than the byte budget of the cap is refused from its size alone (a sparse file
// of 100 MiB: no disk is used and nothing is read).
TEST_F(MeshImportTest, FileOverTheByteBudgetIsRefusedUnread) {
  const fs::path file = write("big.obj", "v 0 0 0\n");
  fs::resize_file(file, 100u << 20);
  MeshImportOptions options;
  options.max_triangles = 1000;
  const std::string what = refusal(file, options);
  EXPECT_NE(what.find("exceeds the budget"), std::string::npos) << what;
}

// Inputs that send assimp 5.2.5 into an endless loop (found by mutating the test files) are
// refused before it reads them.
TEST_F(MeshImportTest, PlyHeaderWithoutEndIsRefused) {
  const std::string ply = test::ply_ascii(test::unit_cube());
  const std::string what = refusal(write("cut.ply", ply.substr(0, ply.find("end_header") - 10)));
  EXPECT_NE(what.find("end_header"), std::string::npos) << what;
}

// A face without corners (as a truncated PLY gives) makes assimp's triangulation abort.
TEST_F(MeshImportTest, FaceWithoutCornersIsRefused) {
  std::string ply = test::ply_ascii(test::unit_cube());
  ply.replace(ply.find("3 0 2 1"), 7, "0");  // a face of no corners
  const std::string what = refusal(write("no_corners.ply", ply));
  EXPECT_NE(what.find("has no corners"), std::string::npos) << what;
}

TEST_F(MeshImportTest, ColladaWithTooFewOrBrokenIndicesIsRefused) {
  const std::string text = test::collada({{"box", test::unit_cube()}}, "Z_UP");
  std::string short_p = text;
  short_p.erase(short_p.find("</p>") - 2, 2);  // the last index of 36
  const std::string what = refusal(write("short.dae", short_p));
  EXPECT_NE(what.find("needs 36 indices, its <p> has 35"), std::string::npos) << what;
  std::string broken = text;
  broken[broken.find("<p>") + 4] = '\x16';
  EXPECT_NE(refusal(write("broken.dae", broken)).find("not an index"), std::string::npos);
  std::string uncounted = text;  // assimp crashes (SIGSEGV) on a <float_array> without its count
  uncounted.replace(uncounted.find(" count=", uncounted.find("<float_array")), 7, " cWunt=");
  EXPECT_NE(refusal(write("uncounted.dae", uncounted)).find("<float_array> has an unusable count"), std::string::npos);
  // assimp reads a .dae file as Collada whatever it starts with, and so is it checked.
  EXPECT_NE(refusal(write("ply.dae", "ply\n" + uncounted)).find("<float_array> has an unusable count"), std::string::npos);
}

TEST_F(MeshImportTest, PlyUnknownTypeAndOffFaceOfTooManyCornersAreRefused) {
  std::string ply = test::ply_ascii(test::unit_cube());
  ply.replace(ply.find("property float y"), 16, "property flqat y");
  EXPECT_NE(refusal(write("type.ply", ply)).find("PLY property type 'flqat' unknown"), std::string::npos);
  std::string off = test::off_text(test::unit_cube());
  off.replace(off.rfind("\n3 "), 3, "\n999999999993 ");
  EXPECT_NE(refusal(write("corners.off", off)).find("999999999993 corners"), std::string::npos);
}

TEST_F(MeshImportTest, PlyAndOffHeadersOverTheFileAreRefused) {
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 10\nproperty list uchar int "
                          "vertex_indices\nend_header\n";
  EXPECT_NE(refusal(write("liar.ply", ply)).find("vertices"), std::string::npos);
  // assimp reads the count of an element it does not know from its name's digits (found by fuzzing).
  const std::string named = "ply\nformat ascii 1.0\nelement 99999999999999999999999999999999vertex 8\nproperty float x\n"
                            "end_header\n0\n";
  EXPECT_NE(refusal(write("named.ply", named)).find("PLY element name '99999999999999999999999999999999vertex' starts with a digit"),
            std::string::npos);
  // Short of lines, assimp reads the last one again for the entries left: here as both faces.
  const std::string reread = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 1\n39999999931 2 1 0\n";
  EXPECT_NE(refusal(write("reread.ply", reread)).find("PLY face 0: list length 39999999931 does not fit its type uchar"),
            std::string::npos) << refusal(write("reread.ply", reread));
  // A binary body that ends early: assimp reads on past its end (bytes 0x0a: the missing face's
  // uint length became 168430090, 1.4 GB reserved). Long enough for the header's least bytes.
  std::string cut = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 2\nproperty list uint int vertex_indices\nend_header\n";
  const auto append = [&cut](auto value) {  // little-endian, as the machines this runs on
    cut.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  for (const float coordinate : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) append(coordinate);
  const auto append_face = [&](std::uint32_t a, std::uint32_t b) {
    for (const std::uint32_t word : {3u, 0u, a, b}) append(word);
  };
  append_face(1, 2);  // face 1 missing
  EXPECT_NE(refusal(write("cut.ply", cut)).find("PLY face 1: the binary body ends inside it (of 2 declared; truncated)"),
            std::string::npos);
  append_face(2, 1);  // with it the file is read
  EXPECT_FALSE(import_mesh(write("whole.ply", cut)).objects.empty());
  const std::string off = "OFF\n8 90000000 0\n0 0 0\n";
  EXPECT_NE(refusal(write("liar.off", off)).find("90000000"), std::string::npos);
  // assimp takes the counts from the words after the keyword, whatever they hold after their digits.
  const std::string word = "OFF\n4 44444444444OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";
  EXPECT_NE(refusal(write("word.off", word)).find("44444444444 faces"), std::string::npos);
  const std::string joined = "COFF8 90000000 0\n0 0 0\n";
  EXPECT_NE(refusal(write("joined.off", joined)).find("90000000"), std::string::npos);
  const std::string dimension = "nOFF 3 8 90000000 0\n0 0 0\n";
  EXPECT_NE(refusal(write("dimension.off", dimension)).find("90000000"), std::string::npos);
}

}  // namespace
}  // namespace rrsim
