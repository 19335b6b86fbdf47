// ASan: Fast DDS 2.9.1's RTPSReader destructor frees with the wrong size (new-delete-type-mismatch inside
// libfastrtps on every delete_datareader): that one check is off in every test and helper process of
// tests/service that makes a DDS participant (linked into each, CMakeLists.txt); all others stay on. The children
// they start get it from ASAN_OPTIONS (support/daemon.hpp). Other builds never call this.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
