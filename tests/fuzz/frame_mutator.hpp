#pragma once
// libFuzzer's custom mutator for the packet targets: after the usual mutation, seven mutants
// in eight get, for every datagram of the stream (datagram_stream.hpp), the tag its bytes need
// under the test key, so the fuzzer reaches the checks behind the tag (session, replay window,
// freshness, values) instead of being stopped by it at almost every input. The eighth mutant,
// and any datagram whose record is marked forged, keeps the tag it has, so the tag check
// itself stays exercised. Include from exactly one file of a fuzz target (it defines the hook).

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/packet.hpp"
#include "tests/fuzz/datagram_stream.hpp"
#include "tests/fuzz/fuzz_link.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  namespace p = teleop::protocol;
  namespace f = teleop::fuzz;
  size = LLVMFuzzerMutate(data, size, max_size);
  if (seed % 8 == 0) {
    return size;
  }
  const std::span<std::uint8_t> input(data, size);
  const f::Records records = f::parse_records(input);
  for (std::size_t i = 0; i < records.count; ++i) {
    const f::Record& r = records.at[i];
    if (!r.forged && r.size >= p::kTagBytes) {
      const std::span<std::uint8_t> d = input.subspan(r.offset, r.size);
      f::fuzz_auth().tag(d.first(r.size - p::kTagBytes), d.last<p::kTagBytes>());
    }
  }
  return size;
}
