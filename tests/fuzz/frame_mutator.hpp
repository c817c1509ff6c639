#pragma once
// libFuzzer's custom mutator for the packet targets: after the usual mutation, most mutants
// get the CRC-32 trailer their bytes need, so the fuzzer reaches the value checks behind
// the frame check instead of being stopped by it at almost every input. One mutant in
// eight keeps the trailer it has, so the CRC check itself stays exercised. Include from
// exactly one file of a fuzz target (it defines the hook).

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/packet.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  namespace p = teleop::protocol;
  size = LLVMFuzzerMutate(data, size, max_size);
  if (size >= p::kHeaderBytes + p::kCrcBytes && seed % 8 != 0) {
    p::put_crc(std::span<std::uint8_t>(data, size), size);
  }
  return size;
}
