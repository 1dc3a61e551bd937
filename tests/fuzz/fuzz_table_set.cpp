// libFuzzer target: the three table files together (sections split by '%%' lines), written to
// files and read by topo::load_tables().
// The invariants are in invariants.hpp; a violation aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>

#include "invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  topo_fuzz::abort_on_violation(topo_fuzz::check_table_set(topo_fuzz::bytes(data, size)));
  return 0;
}
