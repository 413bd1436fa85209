// libFuzzer target: the XML tokenizer, the URDF subset reader and the RABBIT mapping must either
// succeed or throw io::ParseError on any input (no crash, no other exception, no UB).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "minnorm/io/urdf.hpp"
#include "minnorm/rabbit/urdf_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto robot = minnorm::io::parse_urdf(text, "fuzz.urdf");
    (void)minnorm::rabbit::rabbit_from_urdf(robot);
  } catch (const minnorm::io::ParseError&) {
  }
  return 0;
}
