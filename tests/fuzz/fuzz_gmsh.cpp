// libFuzzer harness for the gmsh MSH 4.1 reader (include/cfebi/io/gmsh.hpp, read_gmsh) and the
// mesh checks the case runner applies next (mesh::check_mesh).
//
// Any input must end in a mesh, or a cfebi::invalid_argument (or numerical_error) naming the problem (the runner turns
// it into its message and exit code 2). Another exception type, a crash, a sanitizer report, an
// allocation the input merely announces (a node count of 10^12) or a hang is a defect: the
// harness aborts on a foreign exception so that libFuzzer keeps the input.
//
// Build: cmake -DCFEBI_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (tests/fuzz/CMakeLists.txt);
// run:   build-fuzz/tests/fuzz/fuzz_gmsh -max_total_time=60 tests/fuzz/corpus/gmsh
#include <cfebi/element/hex20.hpp>
#include <cfebi/io/gmsh.hpp>
#include <cfebi/mesh/quality.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto m = cfebi::io::read_gmsh<cfebi::element::Hex20>(in);
    cfebi::mesh::check_mesh(m);
  } catch (const cfebi::invalid_argument&) {
    // the expected way to refuse an input
  } catch (const cfebi::numerical_error&) {
    // a mesh that reads but fails a numerical check (an inverted element's Jacobian)
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_gmsh: threw a %s, not a cfebi::invalid_argument: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
