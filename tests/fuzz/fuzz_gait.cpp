// libFuzzer target: the gait file reader must either succeed or throw io::ParseError on any input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "minnorm/rabbit/gait_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)minnorm::rabbit::parse_gait(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz_gait.txt");
  } catch (const minnorm::io::ParseError&) {
  }
  return 0;
}
