// libFuzzer harness for the case-file parser (examples/cfebi-run/case_file.hpp, parse_case).
//
// Any input must end in a parsed Case or a CaseError (the message the runner prints with exit
// code 2). Anything else — another exception type, a crash, a sanitizer report, a hang — is a
// defect: the harness aborts on a foreign exception so that libFuzzer keeps the input.
//
// Build: cmake -DCFEBI_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (tests/fuzz/CMakeLists.txt);
// run:   build-fuzz/tests/fuzz/fuzz_case_file -max_total_time=60 tests/fuzz/corpus/case_file
#include "../../examples/cfebi-run/case_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cfebi_run::parse_case(text);
  } catch (const cfebi_run::CaseError&) {
    // the expected way to refuse an input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_case_file: parse_case threw a %s, not a CaseError: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
