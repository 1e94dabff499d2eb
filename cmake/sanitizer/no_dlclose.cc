// Linked into executables of sanitizer builds only (PS1X_SANITIZE). LeakSanitizer checks for
// leaks at exit, after the Vulkan loader has dlclose()d the ICD and layers; a leak inside an
// unloaded library shows as "<unknown module>" and no suppression can name it. Keeping every
// library mapped (dlclose does nothing) lets .ci/lsan.supp match such leaks by library name.
// The executable's definition interposes the C library's for every shared library.
extern "C" int dlclose(void*) {
  return 0;
}
