// The C interface between orchidc and its image module (a plain struct and functions,
// so that no C++ or OpenImageIO type crosses the dlopen boundary).
#pragma once

extern "C" {

#define ORCHID_IMAGING_ABI 2

struct OrchidImageCompare {
  int width_a, height_a, width_b, height_b, channels_a, channels_b;
  double mean_error, rms_error, max_error;
  int max_x, max_y;
  long long pixels, pixels_over;
  int failed_image;   // 0 none, 1 A, 2 B, 3 the diff image could not be written
  char error[512];    // what went wrong, when the call returns 0
};

typedef int (*OrchidImagingAbi)(void);
typedef int (*OrchidCompareImages)(const char* a, const char* b, double threshold, const char* diff_path,
                                   struct OrchidImageCompare* out);
}
