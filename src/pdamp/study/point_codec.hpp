#pragma once
// The results of one point as bytes, and back: what a finished point's record (the journal of a
// result folder), a shard's folder and an MPI message carry. Every field is written as its exact
// bit pattern (little-endian 64-bit words), so a decoded result is bitwise the one computed and
// tables written from it are byte-identical to an uninterrupted run's.
// Decoding checks the length: a payload of another layout (another version) throws pdamp::Error.
#include <string>
#include <string_view>

#include "pdamp/study/frequency_point.hpp"
#include "pdamp/study/isolated_damper.hpp"

namespace pdamp::study {

// Bumped whenever a result struct changes: a record of another layout is refused.
inline constexpr int kPointCodecVersion = 1;

std::string encode_point(const FrequencyPointResult& r);
FrequencyPointResult decode_frequency_point(std::string_view bytes);

std::string encode_point(const DamperPointResult& r);
DamperPointResult decode_drive_point(std::string_view bytes);

}  // namespace pdamp::study
