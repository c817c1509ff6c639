// Must NOT link: a Cortex-M program that uses operator new (see no_heap_probe.cpp).

int main() {
  int* volatile p = new int(7);
  return *p == 7 ? 0 : 1;
}
