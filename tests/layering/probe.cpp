// A probe of the build's layering (src/CMakeLists.txt): compiled as part of the stage
// ORCHID_PROBE_STAGE with an include of ORCHID_PROBE_HEADER. tests/CMakeLists.txt builds
// it once with a header of a stage below (which must compile) and once with each of a few
// headers above or beside (which must not), so the pipeline's order is the build's.
#include ORCHID_PROBE_HEADER

int orchid_layering_probe() { return 0; }
