// Must NOT link: a Cortex-M program that calls malloc. tests/targets/CMakeLists.txt builds
// it in a CTest that expects the link to stop with the linker script's no-heap message,
// proving that linker/cortex_m_sections.ld rejects any allocator.

#include <cstdlib>

int main() {
  void* volatile p = std::malloc(16);
  return p == nullptr ? 1 : 0;
}
