// .npy headers and dtypes, .npz archives (written here with libzip) and the
// SMPL-X importer on synthetic takes with known rotations.
#include <gtest/gtest.h>
#include <zip.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "mocap/mocap_import.h"
#include "mocap/npz_archive.h"
#include "mocap/smplx_npz.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

// A version-1 .npy: header padded with spaces to a multiple of 64 bytes.
std::string npy(const std::string& descr, const std::string& shape, const std::string& data, bool fortran = false) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  return out + header + data;
}

template <class T>
std::string raw(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

TEST(Npy, ReadsDtypesShapesAndOrders) {
  NpyArray a = parse_npy(npy("<f4", "(2, 3)", raw<float>({1, 2, 3, 4, 5, 6})), "a");
  EXPECT_EQ(a.shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(a.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(a.shape_string(), "(2, 3)");
  // Fortran order: the file lists columns first.
  a = parse_npy(npy("<f8", "(2, 3)", raw<double>({1, 4, 2, 5, 3, 6}), true), "f");
  EXPECT_EQ(a.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  a = parse_npy(npy("<i4", "()", raw<int32_t>({30})), "scalar");
  EXPECT_TRUE(a.shape.empty());
  EXPECT_EQ(a.values, std::vector<double>{30});
  a = parse_npy(npy("<i8", "(2,)", raw<int64_t>({-5, 7})), "i8");
  EXPECT_EQ(a.values, (std::vector<double>{-5, 7}));
  EXPECT_EQ(a.shape_string(), "(2,)");
  a = parse_npy(npy("|u1", "(2,)", std::string("\xff\x01", 2)), "u1");
  EXPECT_EQ(a.values, (std::vector<double>{255, 1}));
  a = parse_npy(npy("|i1", "(1,)", std::string("\xfe", 1)), "i1");
  EXPECT_EQ(a.values, std::vector<double>{-2});
  a = parse_npy(npy(">f8", "(1,)", std::string("\x3f\xf8\0\0\0\0\0\0", 8)), "be");  // 1.5 big-endian
  EXPECT_EQ(a.values, std::vector<double>{1.5});
  a = parse_npy(npy("<f4", "(0, 165)", ""), "empty");
  EXPECT_EQ(a.numel(), 0);
}

void expect_npy_error(const std::string& bytes, const std::string& fragment) {
  try {
    parse_npy(bytes, "x.npy");
    ADD_FAILURE() << "accepted; expected '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Npy, RejectsWhatItCannotReadExactly) {
  const std::string four = raw<float>({1, 2, 3, 4});
  expect_npy_error(npy("|O", "(4,)", four), "object array");
  expect_npy_error(npy("<U9", "(1,)", std::string(36, 'a')), "string array");
  expect_npy_error(npy("<c8", "(1,)", std::string(8, 0)), "not a real number");
  expect_npy_error(npy("<f2", "(2,)", four), "item size");
  std::string structured = npy("<f4", "(4,)", four);
  structured.replace(structured.find("'<f4'"), 5, "[('a', '<f4')]");
  expect_npy_error(structured, "structured");
  expect_npy_error(npy("<f4", "(5,)", four), "(5,) of '<f4' is larger than the 16 data bytes");
  expect_npy_error(npy("<f4", "(3,)", four), "needs 12 data bytes");
  expect_npy_error(npy("<f4", "(4611686018427387904, 4)", four), "larger than");
  expect_npy_error(npy("<f4", "(-1,)", four), "non-negative integer");
  std::string no_shape = npy("<f4", "(4,)", four);
  no_shape.replace(no_shape.find("'shape'"), 7, "'shapf'");
  expect_npy_error(no_shape, "no 'shape'");
  expect_npy_error("\x93NUMPX\x01\x00", "magic");
  std::string v9 = npy("<f4", "(4,)", four);
  v9[6] = 9;
  expect_npy_error(v9, "format version 9");
  const std::string good = npy("<f4", "(4,)", four);
  for (size_t n = 0; n < good.size(); ++n)
    EXPECT_THROW(parse_npy(good.substr(0, n), "cut.npy"), Error) << n;
}

// Writes an .npz with libzip; `deflate` compresses like np.savez_compressed.
void write_npz(const std::string& path, const std::map<std::string, std::string>& members, bool deflate = false) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(z, nullptr);
  for (const auto& [name, bytes] : members) {
    zip_source_t* src = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
    const zip_int64_t index = zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE);
    ASSERT_GE(index, 0);
    zip_set_file_compression(z, static_cast<zip_uint64_t>(index), deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  ASSERT_EQ(zip_close(z), 0);
}

// A take of `frames` frames at 30 fps with every rotation zero.
std::map<std::string, std::string> smplx_members(int frames, const std::vector<float>& poses = {}) {
  std::vector<float> p = poses.empty() ? std::vector<float>(static_cast<size_t>(frames) * 165, 0.0f) : poses;
  std::vector<double> trans(static_cast<size_t>(frames) * 3, 0.0);
  for (int f = 0; f < frames; ++f) trans[3 * f + 1] = 1.2;
  return {{"poses.npy", npy("<f4", "(" + std::to_string(frames) + ", 165)", raw(p))},
          {"trans.npy", npy("<f8", "(" + std::to_string(frames) + ", 3)", raw(trans))},
          {"betas.npy", npy("<f4", "(300,)", std::string(1200, 0))},
          {"mocap_frame_rate.npy", npy("<i4", "()", raw<int32_t>({30}))}};
}

TEST(Npz, ReadsStoredAndDeflatedMembers) {
  const std::string dir = test::temp_dir("npz");
  for (bool deflate : {false, true}) {
    const std::string path = dir + (deflate ? "/c.npz" : "/s.npz");
    write_npz(path, smplx_members(4), deflate);
    const NpzFile npz = read_npz(path, {"poses", "mocap_frame_rate", "absent"});
    EXPECT_EQ(npz.keys.size(), 4u);
    EXPECT_EQ(npz.arrays.size(), 2u);
    EXPECT_EQ(npz.arrays.at("poses").shape, (std::vector<int64_t>{4, 165}));
    EXPECT_EQ(npz.arrays.at("mocap_frame_rate").values, std::vector<double>{30});
  }
}

TEST(Npz, RejectsDamagedArchives) {
  const std::string dir = test::temp_dir("npz_bad");
  const std::string path = dir + "/t.npz";
  write_npz(path, smplx_members(4));
  std::string bytes = read_file(path, 1 << 24);
  // Flip a byte of the stored poses data: the CRC no longer matches.
  std::string damaged = bytes;
  const size_t at = damaged.find("\x93NUMPY") + 200;
  damaged[at] = static_cast<char>(damaged[at] ^ 0x55);
  EXPECT_THROW(parse_npz(damaged, "crc.npz", {"poses", "trans", "betas", "mocap_frame_rate"}), Error);
  EXPECT_THROW(parse_npz(bytes.substr(0, bytes.size() - 30), "cut.npz", {"poses"}), Error);
  EXPECT_THROW(parse_npz("not a zip at all", "text.npz", {"poses"}), Error);
  write_npz(path, {{"notes.txt", "hello"}});
  try {
    read_npz(path, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'notes.txt' is not a .npy"), std::string::npos) << e.what();
  }
}

// A deflated member of zeros claiming 1000 times its compressed size is
// refused from the archive's directory, before anything is inflated (it once
// grew a 1.9 MB file to 7.6 GB resident).
TEST(Npz, RefusesMembersThatInflateTooFar) {
  const std::string path = test::temp_dir("npz_bomb") + "/bomb.npz";
  const int64_t frames = (NpzFile::kInflationAllowanceBytes / (165 * 8)) + 1;
  write_npz(path, {{"poses.npy", npy("<f8", "(" + std::to_string(frames) + ", 165)",
                                     std::string(static_cast<size_t>(frames) * 165 * 8, '\0'))}},
            /*deflate=*/true);
  try {
    read_npz(path, {"poses"});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find(path + ":poses.npy"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 64 times as many"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- SMPL-X

const SkeletonSpec& ted() { return skeleton_spec(SkeletonKind::kTedExpressive); }
JointMap smplx_map() {
  return parse_joint_map(nlohmann::json::parse(read_file(test::schema_path("joint_maps/smplx.json"), 1 << 20)), "smplx");
}
glm::dvec3 bone_vec(const Motion& m, int64_t frame, int bone) {
  const float* v = m.dirs.data() + (static_cast<size_t>(frame) * 42 + static_cast<size_t>(bone)) * 3;
  return {v[0], v[1], v[2]};
}
void expect_dir(const glm::dvec3& got, const glm::dvec3& want, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-5) << what << " axis " << k;
}

TEST(SmplxNpz, SkeletonIsTheStandardTree) {
  const SourceSkeleton& s = smplx_skeleton();
  ASSERT_EQ(s.joint_names.size(), 55u);
  EXPECT_EQ(s.joint_names[9], "spine3");
  EXPECT_EQ(s.joint_names[31], "left_pinky1");
  EXPECT_EQ(s.joint_names[34], "left_ring1");
  EXPECT_EQ(s.joint_names[54], "right_thumb3");
  EXPECT_EQ(s.parents[16], 13);  // left_shoulder ← left_collar
  EXPECT_EQ(s.parents[52], 21);  // right_thumb1 ← right_wrist
  for (size_t j = 1; j < 55; ++j) EXPECT_LT(s.parents[j], static_cast<int>(j));
}

TEST(SmplxNpz, KnownRotationsGiveKnownDirections) {
  const std::string dir = test::temp_dir("smplx");
  const std::string path = dir + "/take.npz";
  std::vector<float> poses(2 * 165, 0.0f);
  // Frame 1: left elbow (18) +90° about z lifts the forearm from +x to +y;
  // global orient (0) 180° about y turns the body to face −z.
  poses[165 + 18 * 3 + 2] = static_cast<float>(M_PI / 2);
  poses[165 + 1] = static_cast<float>(M_PI);
  write_npz(path, smplx_members(2, poses));
  MocapImportOptions o;
  o.target_fps = 30;
  const Motion m = import_mocap(path, smplx_map(), o);
  ASSERT_EQ(m.frames, 2);
  EXPECT_EQ(m.provenance.at("source_format"), "smplx_npz");
  EXPECT_EQ(m.provenance.at("source_fps"), "30.000000");
  EXPECT_EQ(m.provenance.count("approximated_joints"), 0u);
  // Rest: TED's x is the character's left, y down, z back.
  expect_dir(bone_vec(m, 0, 0), {0, -1, 0}, "spine→neck");
  expect_dir(bone_vec(m, 0, 3), {1, 0, 0}, "left upper arm");
  expect_dir(bone_vec(m, 0, 4), {1, 0, 0}, "left forearm");
  expect_dir(bone_vec(m, 0, 21), {-1, 0, 0}, "right forearm");
  EXPECT_LT(bone_vec(m, 0, 17).z, -0.5);  // left thumb points forward (−z)
  // Frame 1: turned 180°, the left upper arm points to the character's left
  // still, which is now −x in the camera frame; the forearm points up.
  expect_dir(bone_vec(m, 1, 3), {-1, 0, 0}, "turned left upper arm");
  expect_dir(bone_vec(m, 1, 4), {0, -1, 0}, "raised left forearm");
  EXPECT_LT(bone_vec(m, 1, 8).y, -0.9);  // middle finger follows the forearm

  o.representation = DirRepresentation::kRealLength;
  const Motion r = import_mocap(path, smplx_map(), o);
  EXPECT_EQ(r.provenance.at("bone_lengths"), "ted_expressive table");
  for (int b = 0; b < 42; ++b) EXPECT_NEAR(glm::length(bone_vec(r, 1, b)), ted().bones[b].length, 1e-6) << b;
}

void expect_smplx_error(const std::map<std::string, std::string>& members, const std::string& fragment) {
  const std::string path = test::temp_dir("smplx_bad") + "/bad.npz";
  write_npz(path, members);
  try {
    read_smplx_npz(path);
    ADD_FAILURE() << "accepted; expected '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SmplxNpz, RejectsUnusableTakes) {
  auto m = smplx_members(3);
  m.erase("poses.npy");
  expect_smplx_error(m, "no 'poses'");
  m = smplx_members(3);
  m["poses.npy"] = npy("<f4", "(3, 156)", std::string(3 * 156 * 4, 0));
  expect_smplx_error(m, "(3, 156)");
  m = smplx_members(3);
  m["poses.npy"] = npy("|O", "(3, 165)", std::string(3 * 165 * 8, 0));
  expect_smplx_error(m, "object array");
  std::vector<float> p(3 * 165, 0.0f);
  p[165 + 7] = NAN;
  m = smplx_members(3, p);
  expect_smplx_error(m, "frame 1, column 7 is not finite");
  m = smplx_members(3);
  m["trans.npy"] = npy("<f8", "(2, 3)", std::string(48, 0));
  expect_smplx_error(m, "'trans' has shape (2, 3)");
  m = smplx_members(3);
  m["mocap_frame_rate.npy"] = npy("<i4", "()", raw<int32_t>({0}));
  expect_smplx_error(m, "outside (0, 1000]");
  // No frame rate: readable, but importing needs source_fps.
  m = smplx_members(3);
  m.erase("mocap_frame_rate.npy");
  const std::string path = test::temp_dir("smplx_nofps") + "/t.npz";
  write_npz(path, m);
  EXPECT_EQ(read_smplx_npz(path).fps, 0);
  EXPECT_THROW(import_mocap(path, smplx_map()), Error);
  MocapImportOptions o;
  o.source_fps = 30;
  EXPECT_EQ(import_mocap(path, smplx_map(), o).frames, 2);
  EXPECT_EQ(list_mocap_joints(path).joint_names.size(), 55u);
}

}  // namespace
}  // namespace c2g2
