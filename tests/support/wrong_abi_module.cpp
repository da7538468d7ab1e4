// A stand-in for an orchidc-imaging.so from another version of orchidc: it loads, but
// its ABI number is not this orchidc's, so the imaging tests can see it refused.
#include "imaging/module_abi.h"

extern "C" __attribute__((visibility("default"))) int orchid_imaging_abi() { return ORCHID_IMAGING_ABI + 1; }
