// libFuzzer target: tables/az_bins.txt through topo::parse_az_bins().
// The invariants are in invariants.hpp; a violation aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>

#include "invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  topo_fuzz::abort_on_violation(topo_fuzz::check_az_bins(topo_fuzz::bytes(data, size)));
  return 0;
}
