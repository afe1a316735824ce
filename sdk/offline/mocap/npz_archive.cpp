#include "mocap/npz_archive.h"

#include <zip.h>

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "io/atomic_file.h"

namespace c2g2 {
namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

std::string zip_problem(zip_error_t* error) {
  std::string text = zip_error_strerror(error);
  zip_error_fini(error);
  return text;
}

std::string read_member(zip_t* archive, zip_uint64_t index, const std::string& label) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive, index, 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
    fail(ErrorCode::kParse, label + ": cannot read its size (" + zip_strerror(archive) + ")");
  if (st.size > NpzFile::kMaxMemberBytes)
    fail(ErrorCode::kParse, label + ": " + std::to_string(st.size) + " bytes is more than the limit of " +
                                std::to_string(NpzFile::kMaxMemberBytes));
  if (!(st.valid & ZIP_STAT_COMP_SIZE))
    fail(ErrorCode::kParse, label + ": cannot read its compressed size (" + zip_strerror(archive) + ")");
  if (st.size > NpzFile::kInflationAllowanceBytes && st.size / NpzFile::kMaxInflationRatio > st.comp_size)
    fail(ErrorCode::kParse, label + ": " + std::to_string(st.comp_size) + " compressed bytes claim to inflate to " +
                                std::to_string(st.size) + ", more than " +
                                std::to_string(NpzFile::kMaxInflationRatio) + " times as many");
  std::unique_ptr<zip_file_t, ZipFileCloser> file(zip_fopen_index(archive, index, 0));
  if (!file) fail(ErrorCode::kParse, label + ": cannot open (" + zip_strerror(archive) + ")");
  std::string bytes(static_cast<size_t>(st.size), '\0');
  const zip_int64_t got = zip_fread(file.get(), bytes.data(), st.size);
  if (got < 0 || static_cast<zip_uint64_t>(got) != st.size)
    fail(ErrorCode::kParse, label + ": damaged member (" + zip_file_strerror(file.get()) + ")");
  // Reading past the end is what makes libzip compare the CRC.
  char extra;
  if (zip_fread(file.get(), &extra, 1) != 0)
    fail(ErrorCode::kParse, label + ": damaged member (" + zip_file_strerror(file.get()) + ")");
  return bytes;
}

}  // namespace

NpzFile read_npz(const std::string& path, const std::vector<std::string>& wanted) {
  return parse_npz(read_file(path, NpzFile::kMaxFileBytes), path, wanted);
}

NpzFile parse_npz(const std::string& bytes, const std::string& label, const std::vector<std::string>& wanted) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!source) fail(ErrorCode::kParse, label + ": " + zip_problem(&error));
  std::unique_ptr<zip_t, ZipCloser> archive(zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error));
  if (!archive) {
    zip_source_free(source);
    fail(ErrorCode::kParse, label + ": not a valid .npz (zip) archive: " + zip_problem(&error));
  }
  zip_error_fini(&error);

  NpzFile npz;
  const zip_int64_t count = zip_get_num_entries(archive.get(), 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* raw = zip_get_name(archive.get(), static_cast<zip_uint64_t>(i), 0);
    if (!raw) fail(ErrorCode::kParse, label + ": member " + std::to_string(i) + " has no readable name");
    std::string key = raw;
    if (key.size() < 5 || key.compare(key.size() - 4, 4, ".npy") != 0)
      fail(ErrorCode::kParse, label + ": member '" + key + "' is not a .npy array, so this is not an .npz archive");
    key.resize(key.size() - 4);
    if (std::find(npz.keys.begin(), npz.keys.end(), key) != npz.keys.end())
      fail(ErrorCode::kParse, label + ": member '" + key + ".npy' appears twice");
    npz.keys.push_back(key);
    if (std::find(wanted.begin(), wanted.end(), key) == wanted.end()) continue;
    const std::string member_label = label + ":" + raw;
    npz.arrays[key] = parse_npy(read_member(archive.get(), static_cast<zip_uint64_t>(i), member_label), member_label);
  }
  return npz;
}

}  // namespace c2g2
