#include "mocap/npy_array.h"

#include <cstring>
#include <limits>
#include <map>

#include "core/error.h"

namespace c2g2 {
namespace {

// A value of the header's Python dict literal; only what .npy headers use.
struct HeaderValue {
  enum class Kind { kString, kBool, kTuple, kOther } kind = Kind::kOther;
  std::string text;
  bool flag = false;
  std::vector<int64_t> items;
};

class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& label) : s_(text), label_(label) {}

  std::map<std::string, HeaderValue> dict() {
    std::map<std::string, HeaderValue> out;
    expect('{');
    while (peek() != '}') {
      const std::string key = string();
      expect(':');
      if (out.count(key)) bad("key '" + key + "' appears twice");
      out[key] = value();
      if (peek() == ',') ++pos_;
      else if (peek() != '}') bad("expected ',' or '}' after the value of '" + key + "'");
    }
    ++pos_;
    if (peek() != '\0') bad("unexpected text after the dictionary");
    return out;
  }

 private:
  [[noreturn]] void bad(const std::string& why) const {
    fail(ErrorCode::kParse, label_ + ": invalid .npy header: " + why);
  }
  char peek() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t')) ++pos_;
    return pos_ < s_.size() ? s_[pos_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) bad(std::string("expected '") + c + "'");
    ++pos_;
  }
  bool literal(const char* word) {
    const size_t n = std::strlen(word);
    if (s_.compare(pos_, n, word) != 0) return false;
    pos_ += n;
    return true;
  }
  std::string string() {
    const char quote = peek();
    if (quote != '\'' && quote != '"') bad("expected a quoted string");
    const size_t end = s_.find(quote, ++pos_);
    if (end == std::string::npos) bad("unterminated string");
    std::string out = s_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return out;
  }
  int64_t integer() {
    peek();
    int64_t v = 0;
    const size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
      if (v > (std::numeric_limits<int64_t>::max() - 9) / 10) bad("a dimension is too large");
      v = v * 10 + (s_[pos_++] - '0');
    }
    if (pos_ == start) bad("expected a non-negative integer in the shape");
    return v;
  }
  HeaderValue value() {
    HeaderValue v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.kind = HeaderValue::Kind::kString;
      v.text = string();
    } else if (literal("True")) {
      v.kind = HeaderValue::Kind::kBool;
      v.flag = true;
    } else if (literal("False")) {
      v.kind = HeaderValue::Kind::kBool;
    } else if (c == '(') {
      v.kind = HeaderValue::Kind::kTuple;
      ++pos_;
      while (peek() != ')') {
        v.items.push_back(integer());
        if (peek() == ',') ++pos_;
        else if (peek() != ')') bad("expected ',' or ')' in the shape");
      }
      ++pos_;
    } else if (c == '[') {
      // A list descr is a structured dtype; skip it to report that clearly.
      int depth = 0;
      do {
        if (pos_ >= s_.size()) bad("unterminated list");
        if (s_[pos_] == '[') ++depth;
        if (s_[pos_] == ']') --depth;
        ++pos_;
      } while (depth > 0);
    } else {
      bad("unexpected value");
    }
    return v;
  }

  const std::string& s_;
  const std::string& label_;
  size_t pos_ = 0;
};

struct DType {
  char kind;  // 'f', 'i', 'u', 'b'
  size_t size;
  bool big_endian;
};

DType parse_descr(const std::string& descr, const std::string& label) {
  auto unsupported = [&](const std::string& what) -> void {
    fail(ErrorCode::kParse, label + ": unsupported .npy dtype '" + descr + "' (" + what + ")");
  };
  if (descr.size() < 2) unsupported("too short");
  const char order = descr[0];
  if (order != '<' && order != '>' && order != '|' && order != '=') unsupported("unknown byte order");
  const char kind = descr[1];
  if (kind == 'O') unsupported("an object array, which only Python's pickle can read");
  if (kind == 'U' || kind == 'S' || kind == 'a') unsupported("a string array");
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') unsupported("not a real number type");
  const std::string digits = descr.substr(2);
  size_t size = 0;
  if (digits == "1") size = 1;
  else if (digits == "2") size = 2;
  else if (digits == "4") size = 4;
  else if (digits == "8") size = 8;
  if (size == 0 || (kind == 'f' && size < 4) || (kind == 'b' && size != 1)) unsupported("unsupported item size");
  return {kind, size, order == '>'};
}

double decode(const unsigned char* p, const DType& t) {
  uint64_t bits = 0;
  for (size_t i = 0; i < t.size; ++i) {
    const size_t byte = t.big_endian ? i : t.size - 1 - i;
    bits = (bits << 8) | p[byte];
  }
  switch (t.kind) {
    case 'f':
      if (t.size == 4) {
        const uint32_t b32 = static_cast<uint32_t>(bits);
        float f;
        std::memcpy(&f, &b32, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
      }
    case 'i': {
      const unsigned shift = static_cast<unsigned>(64 - 8 * t.size);
      return static_cast<double>(static_cast<int64_t>(bits << shift) >> shift);  // sign-extend
    }
    case 'b':
      return bits != 0 ? 1.0 : 0.0;
    default:
      return static_cast<double>(bits);
  }
}

}  // namespace

std::string NpyArray::shape_string() const {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

NpyArray parse_npy(const std::string& bytes, const std::string& label) {
  auto bad = [&](const std::string& why) -> void { fail(ErrorCode::kParse, label + ": not a valid .npy array: " + why); };
  static const char kMagic[] = "\x93NUMPY";
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic) != 0) bad("no \\x93NUMPY magic");
  const auto byte = [&](size_t i) { return static_cast<uint8_t>(bytes[i]); };
  const int major = byte(6);
  if (major < 1 || major > 3) bad("unknown format version " + std::to_string(major) + "." + std::to_string(byte(7)));
  size_t header_len = 0, header_start = 0;
  if (major == 1) {
    header_len = byte(8) | (size_t(byte(9)) << 8);
    header_start = 10;
  } else {
    if (bytes.size() < 12) bad("truncated header length");
    header_len = byte(8) | (size_t(byte(9)) << 8) | (size_t(byte(10)) << 16) | (size_t(byte(11)) << 24);
    header_start = 12;
  }
  if (header_len > NpyArray::kMaxHeaderBytes) bad("header of " + std::to_string(header_len) + " bytes is too large");
  if (header_len > bytes.size() - header_start) bad("the file ends inside the header");
  const std::string header = bytes.substr(header_start, header_len);
  auto fields = HeaderParser(header, label).dict();

  NpyArray array;
  const auto& descr = fields["descr"];
  if (descr.kind != HeaderValue::Kind::kString) {
    if (fields.count("descr") && descr.kind == HeaderValue::Kind::kOther)
      fail(ErrorCode::kParse, label + ": unsupported .npy dtype (a structured array)");
    bad("the header has no 'descr' string");
  }
  const auto& order = fields["fortran_order"];
  if (order.kind != HeaderValue::Kind::kBool) bad("the header has no 'fortran_order' True/False");
  const auto& shape = fields["shape"];
  if (shape.kind != HeaderValue::Kind::kTuple) bad("the header has no 'shape' tuple");
  if (shape.items.size() > NpyArray::kMaxDims) bad("more than " + std::to_string(NpyArray::kMaxDims) + " dimensions");
  array.descr = descr.text;
  array.shape = shape.items;
  const DType type = parse_descr(array.descr, label);

  // The element count is checked against the data actually present before
  // anything is allocated, which also rules out overflow.
  const size_t data_bytes = bytes.size() - header_start - header_len;
  const size_t max_elements = data_bytes / type.size;
  size_t numel = 1;
  for (int64_t d : array.shape)
    if (d == 0) numel = 0;
  for (int64_t d : array.shape) {
    if (numel == 0) break;
    if (numel > max_elements / static_cast<size_t>(d))
      bad("shape " + array.shape_string() + " of '" + array.descr + "' is larger than the " +
          std::to_string(data_bytes) + " data bytes");
    numel *= static_cast<size_t>(d);
  }
  if (numel * type.size != data_bytes)
    bad("shape " + array.shape_string() + " of '" + array.descr + "' needs " + std::to_string(numel * type.size) +
        " data bytes, the file holds " + std::to_string(data_bytes));

  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + header_start + header_len);
  array.values.resize(numel);
  if (!order.flag || array.shape.size() < 2) {
    for (size_t i = 0; i < numel; ++i) array.values[i] = decode(data + i * type.size, type);
  } else {
    // Fortran order: the first index varies fastest in the file.
    const size_t dims = array.shape.size();
    std::vector<size_t> index(dims);
    for (size_t c = 0; c < numel; ++c) {
      size_t rest = c, f = 0, stride = 1;
      for (size_t k = dims; k-- > 0;) {
        index[k] = rest % static_cast<size_t>(array.shape[k]);
        rest /= static_cast<size_t>(array.shape[k]);
      }
      for (size_t k = 0; k < dims; ++k) {
        f += index[k] * stride;
        stride *= static_cast<size_t>(array.shape[k]);
      }
      array.values[c] = decode(data + f * type.size, type);
    }
  }
  return array;
}

}  // namespace c2g2
