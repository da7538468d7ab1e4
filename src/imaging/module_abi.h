// The C interface between orchidc and its image module (a plain struct and functions,
// so that no C++ or OpenImageIO type crosses the dlopen boundary).
#pragma once

#include <stddef.h>

extern "C" {

// 3: images are passed as bytes read through orchidc's one door for input files
// (base/input_file.h), with the largest number of values the module may decode.
#define ORCHID_IMAGING_ABI 3

struct OrchidImageCompare {
  int width_a, height_a, width_b, height_b, channels_a, channels_b;
  double mean_error, rms_error, max_error;
  int max_x, max_y;
  long long pixels, pixels_over;
  int failed_image;   // 0 none, 1 A, 2 B, 3 the diff image could not be written
  char error[512];    // what went wrong, when the call returns 0
};

// An image file's bytes; `name` (its path) tells OpenImageIO its format by extension.
struct OrchidImageBytes {
  const char* name;
  const void* data;
  size_t size;
};

typedef int (*OrchidImagingAbi)(void);
// Decodes no image whose width x height x channels is over `max_values` (the module
// checks the declared size before it reads a pixel) or either side over `max_side`.
typedef int (*OrchidCompareImages)(const struct OrchidImageBytes* a, const struct OrchidImageBytes* b, double threshold,
                                   const char* diff_path, long long max_side, long long max_values,
                                   struct OrchidImageCompare* out);
}
