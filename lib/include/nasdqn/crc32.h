// CRC-32 (reflected polynomial 0xEDB88320, as used by zlib and PNG): the
// integrity check of checkpoints and policy blobs. Defined beside the FNV
// hashes of the golden scenario in lib/src/hash.cpp.
#pragma once

#include <cstddef>
#include <cstdint>

namespace nasdqn {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size);

}  // namespace nasdqn
