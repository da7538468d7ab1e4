// Document units: their size in metres and their names in the format.
#include "document/units.h"

namespace orchid {

double metres_per_unit(Units units) {
  switch (units) {
    case Units::Millimetres: return 0.001;
    case Units::Centimetres: return 0.01;
    case Units::Metres: return 1.0;
    case Units::Pixels: return 0.0254 / 96.0;
  }
  return 0.001;
}

const char* units_name(Units units) {
  switch (units) {
    case Units::Millimetres: return "mm";
    case Units::Centimetres: return "cm";
    case Units::Metres: return "m";
    case Units::Pixels: return "px";
  }
  return "mm";
}

}  // namespace orchid
