// FLL text, as `gnp fuzzy eval FILE.fll` and the FLL-backed controllers read it: parsed into a
// system (fuzzy::parse_fll, which read_fll_file and load_system call on the file's text),
// compiled (fuzzy::compiled_engine) and evaluated once at the centre of every input's range.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "fuzzy/compiled_engine.hpp"
#include "fuzzy/fll.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gnp::fuzz::refusing([&] {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const gnp::fuzzy::system s = gnp::fuzzy::parse_fll(text, "fuzz.fll");
    const gnp::fuzzy::compiled_engine e(s);
    auto st = e.make_state();
    std::vector<double> in, out(e.output_count());
    for (const auto& v : s.inputs)
      in.push_back(v.minimum + 0.5 * (v.maximum - v.minimum));
    e.process(st, in.data(), out.data());
  });
  return 0;
}
