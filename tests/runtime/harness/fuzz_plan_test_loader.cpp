// Fuzz target: any bytes given to the plan-test loader yield a suite or diagnostics, never a
// crash, a hang or a sanitizer report; every diagnostic names the file at a real position.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <rapteam/testing/plan_test_loader.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto loaded = rapteam::testing::load_plan_tests_from_text(text, "fuzz.tests.xml");
  if (loaded.ok() == !loaded.errors.empty()) {
    __builtin_trap();
  }
  for (const auto& d : loaded.errors) {
    if (d.where.file != "fuzz.tests.xml" || d.where.line < 1 || d.where.column < 1) {
      __builtin_trap();
    }
  }
  if (loaded.ok() && loaded.value->tests.empty()) {
    __builtin_trap();  // the schema asks for at least one <Test>
  }
  return 0;
}
