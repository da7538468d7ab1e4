// Document units (DESIGN.md section 3, "units"): what one canvas coordinate measures.
#pragma once

namespace orchid {

enum class Units { Millimetres, Centimetres, Metres, Pixels };

// Metres per document unit (pixels are 96 to the inch).
double metres_per_unit(Units units);
const char* units_name(Units units);

}  // namespace orchid
