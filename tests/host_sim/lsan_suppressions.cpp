// LeakSanitizer: cairo's toy text API initialises fontconfig, which keeps its caches until
// the process exits. Those are the libraries' own, not leaks of ours; everything else is
// still reported. LSan reads this hook from the executable at start-up.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libcairo.so\n";
}
