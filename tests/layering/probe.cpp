// A probe of the build's layering (src/CMakeLists.txt): compiled as if it were a file of
// one stage, with an include of ORCHID_PROBE_HEADER. tests/layering/CMakeLists.txt builds
// it with headers of stages below (which must compile) and with headers of stages above
// or beside (which must not), so the pipeline's order is the build's.
#include ORCHID_PROBE_HEADER

int orchid_layering_probe() { return 0; }
