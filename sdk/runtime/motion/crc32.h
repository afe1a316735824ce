// CRC-32 as used by zlib, PNG and gzip (IEEE 802.3, reflected polynomial
// 0xEDB88320, initial value and final xor 0xFFFFFFFF); crc32("123456789") is
// 0xCBF43926. Guards .c2m files against truncation and bit rot.
#pragma once

#include <cstddef>
#include <cstdint>

namespace c2g2 {

uint32_t crc32(const void* data, size_t size);

}  // namespace c2g2
