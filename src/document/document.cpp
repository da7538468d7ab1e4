#include "document/document.h"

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

const char* kind_name(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Sepal: return "sepal";
    case ComponentKind::Petal: return "petal";
    case ComponentKind::Labellum: return "labellum";
    case ComponentKind::Column: return "column";
    case ComponentKind::Cutout: return "cutout";
  }
  return "cutout";
}

int default_layer(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Sepal: return 0;
    case ComponentKind::Petal: return 1;
    case ComponentKind::Cutout: return 1;
    case ComponentKind::Labellum: return 2;
    case ComponentKind::Column: return 3;
  }
  return 1;
}

}  // namespace orchid
